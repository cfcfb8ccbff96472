#include "rig/rig_codec.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace rig {

namespace {

constexpr char kMagic[8] = {'r', 'i', 'g', 's', 'c', 'o', 'p', '1'};

class Writer {
 public:
  explicit Writer(std::string* out) : out_(out) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw bytes only for plain data");
    out_->append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void text(const std::string& s) {
    pod<uint64_t>(s.size());
    out_->append(s);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable<T>::value, "raw bytes only for plain data");
    pod<uint64_t>(v.size());
    if (!v.empty()) out_->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }

 private:
  std::string* out_;
};

// Reads what Writer wrote; every read checks the bytes left first, and a failed read leaves
// the reader failed for good so that callers can test once at the end.
class Reader {
 public:
  explicit Reader(const std::string& in) : p_(in.data()), left_(in.size()) {}
  bool ok() const { return ok_; }
  size_t left() const { return left_; }
  template <class T>
  bool pod(T* v) {
    if (!take(sizeof(T))) return false;
    std::memcpy(v, p_ - sizeof(T), sizeof(T));
    return true;
  }
  bool text(std::string* s) {
    uint64_t n = 0;
    if (!pod(&n) || n > left_) return ok_ = false;
    s->assign(p_, static_cast<size_t>(n));
    take(static_cast<size_t>(n));
    return ok_;
  }
  template <class T>
  bool array(std::vector<T>* v) {
    uint64_t n = 0;
    if (!pod(&n) || n > left_ / sizeof(T)) return ok_ = false;
    v->resize(static_cast<size_t>(n));
    if (n) std::memcpy(v->data(), p_, static_cast<size_t>(n) * sizeof(T));
    take(static_cast<size_t>(n) * sizeof(T));
    return ok_;
  }
  // A count of elements that take at least `min_bytes` each: never more than the bytes left.
  bool count(uint64_t* n, size_t min_bytes) {
    if (!pod(n) || *n > left_ / min_bytes) return ok_ = false;
    return true;
  }

 private:
  bool take(size_t n) {
    if (!ok_ || n > left_) return ok_ = false;
    p_ += n;
    left_ -= n;
    return true;
  }
  const char* p_;
  size_t left_;
  bool ok_ = true;
};

void write_weights(Writer& w, const VertexWeights& v) {
  w.array(v.offsets);
  w.array(v.influences);
}

void read_weights(Reader& r, VertexWeights* v) {
  r.array(&v->offsets);
  r.array(&v->influences);
}

}  // namespace

void encode_rig(const Rig& rig, std::string* out) {
  Writer w(out);
  w.pod(kMagic);
  w.text(rig.source);
  const Skeleton& s = rig.skeleton;
  w.pod<uint64_t>(s.names.size());
  for (const std::string& name : s.names) w.text(name);
  w.array(s.parents);
  w.array(s.rest_local);
  w.array(s.rest_trs);
  w.array(s.inverse_bind);
  w.array(s.flags);
  w.pod<uint64_t>(rig.meshes.size());
  for (const Mesh& m : rig.meshes) {
    w.text(m.name);
    w.array(m.positions);
    w.array(m.normals);
    w.array(m.indices);
    w.pod(m.color);
    w.pod<uint8_t>(m.has_color ? 1 : 0);
    w.pod(m.node_to_model);
    write_weights(w, m.authored);
  }
  w.pod<uint64_t>(rig.clips.size());
  for (const Clip& c : rig.clips) {
    w.text(c.name);
    w.pod(c.duration_ticks);
    w.pod(c.ticks_per_second_raw);
    w.pod(c.ticks_per_second);
    w.pod(c.duration_s);
    w.array(c.joints);
    w.array(c.translation_times_s);
    w.array(c.translation_values);
    w.array(c.rotation_times_s);
    w.array(c.rotation_values);
    w.array(c.scale_times_s);
    w.array(c.scale_values);
    w.array(c.translation_in_tangents);
    w.array(c.translation_out_tangents);
    w.array(c.rotation_in_tangents);
    w.array(c.rotation_out_tangents);
    w.array(c.scale_in_tangents);
    w.array(c.scale_out_tangents);
  }
  w.pod<uint64_t>(rig.warnings.size());
  for (const Diagnostic& d : rig.warnings) {
    w.text(d.code);
    w.text(d.message);
  }
}

bool decode_rig(const std::string& bytes, Rig* out, std::string* error) {
  Reader r(bytes);
  char magic[sizeof kMagic] = {};
  if (!r.pod(&magic) || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    *error = "not an encoded rig";
    return false;
  }
  Rig rig;
  r.text(&rig.source);
  uint64_t n = 0;
  Skeleton& s = rig.skeleton;
  if (r.count(&n, sizeof(uint64_t))) {
    s.names.resize(static_cast<size_t>(n));
    for (std::string& name : s.names) r.text(&name);
  }
  r.array(&s.parents);
  r.array(&s.rest_local);
  r.array(&s.rest_trs);
  r.array(&s.inverse_bind);
  r.array(&s.flags);
  // Every mesh, clip or warning takes more than 8 bytes, which bounds the counts.
  if (r.count(&n, 8)) {
    rig.meshes.resize(static_cast<size_t>(n));
    for (Mesh& m : rig.meshes) {
      r.text(&m.name);
      r.array(&m.positions);
      r.array(&m.normals);
      r.array(&m.indices);
      r.pod(&m.color);
      uint8_t has_color = 0;
      r.pod(&has_color);
      m.has_color = has_color != 0;
      r.pod(&m.node_to_model);
      read_weights(r, &m.authored);
      if (!r.ok()) break;
    }
  }
  if (r.ok() && r.count(&n, 8)) {
    rig.clips.resize(static_cast<size_t>(n));
    for (Clip& c : rig.clips) {
      r.text(&c.name);
      r.pod(&c.duration_ticks);
      r.pod(&c.ticks_per_second_raw);
      r.pod(&c.ticks_per_second);
      r.pod(&c.duration_s);
      r.array(&c.joints);
      r.array(&c.translation_times_s);
      r.array(&c.translation_values);
      r.array(&c.rotation_times_s);
      r.array(&c.rotation_values);
      r.array(&c.scale_times_s);
      r.array(&c.scale_values);
      r.array(&c.translation_in_tangents);
      r.array(&c.translation_out_tangents);
      r.array(&c.rotation_in_tangents);
      r.array(&c.rotation_out_tangents);
      r.array(&c.scale_in_tangents);
      r.array(&c.scale_out_tangents);
      if (!r.ok()) break;
    }
  }
  if (r.ok() && r.count(&n, 16)) {
    rig.warnings.resize(static_cast<size_t>(n));
    for (Diagnostic& d : rig.warnings) {
      r.text(&d.code);
      r.text(&d.message);
      if (!r.ok()) break;
    }
  }
  if (!r.ok()) {
    *error = "the encoded rig is truncated or inconsistent";
    return false;
  }
  if (r.left() != 0) {
    *error = "the encoded rig has " + std::to_string(r.left()) + " bytes of trailing data";
    return false;
  }
  // Enum fields came back as raw bytes: keep only values the sampler knows.
  for (const Clip& c : rig.clips)
    for (const JointChannels& ch : c.joints)
      for (const Track* t : {&ch.translation, &ch.rotation, &ch.scale})
        if (static_cast<uint8_t>(t->interpolation) > static_cast<uint8_t>(Interpolation::kCubicSpline) ||
            static_cast<uint8_t>(ch.pre) > static_cast<uint8_t>(Extrapolation::kRepeat) ||
            static_cast<uint8_t>(ch.post) > static_cast<uint8_t>(Extrapolation::kRepeat)) {
          *error = "the encoded rig names an unknown interpolation or extrapolation";
          return false;
        }
  const std::string invalid = validate(rig);
  if (!invalid.empty()) {
    *error = "the encoded rig is inconsistent: " + invalid;
    return false;
  }
  *out = std::move(rig);
  return true;
}

}  // namespace rig
