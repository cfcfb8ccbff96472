#include "rig/rig_codec.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace rig {

namespace {

constexpr char kMagic[8] = {'r', 'i', 'g', 's', 'c', 'o', 'p', '4'};

template <class T>
constexpr bool kRaw = std::is_trivially_copyable<T>::value && !std::is_same<T, bool>::value;

// Appends each field: plain data as its bytes, strings and vectors as a 64-bit count and then
// their bytes or elements.
class Writer {
 public:
  explicit Writer(std::string* out) : out_(out) {}
  template <class T>
  std::enable_if_t<kRaw<T>> field(const T& v) {
    out_->append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void field(const bool& b) { field(static_cast<uint8_t>(b ? 1 : 0)); }
  void field(const std::string& s) {
    field(static_cast<uint64_t>(s.size()));
    out_->append(s);
  }
  template <class T>
  void field(const std::vector<T>& v);

 private:
  std::string* out_;
};

// Counts the bytes Writer would append, so that encode_rig allocates its output once (a rig with
// textures is megabytes, and a string grown by doubling copies and touches them several times).
class Counter {
 public:
  size_t bytes = 0;
  template <class T>
  std::enable_if_t<kRaw<T>> field(const T&) {
    bytes += sizeof(T);
  }
  void field(const bool&) { bytes += 1; }
  void field(const std::string& s) { bytes += 8 + s.size(); }
  template <class T>
  void field(const std::vector<T>& v);
};

// Reads what Writer wrote; every read checks the bytes left first (counts included, so that a
// corrupt count cannot make it allocate more than the input could hold), and a failed read
// leaves the reader failed for good so that the caller tests once at the end.
class Reader {
 public:
  explicit Reader(const std::string& in) : p_(in.data()), left_(in.size()) {}
  bool ok() const { return ok_; }
  size_t left() const { return left_; }
  template <class T>
  std::enable_if_t<kRaw<T>> field(T& v) {
    if (take(sizeof(T))) std::memcpy(&v, p_ - sizeof(T), sizeof(T));
  }
  void field(bool& b) {
    uint8_t byte = 0;
    field(byte);
    b = byte != 0;
  }
  void field(std::string& s) {
    size_t n = 0;
    if (!count(&n, 1)) return;
    s.assign(p_, n);
    take(n);
  }
  template <class T>
  void field(std::vector<T>& v);

 private:
  // A count of elements that take at least `min_bytes` each: never more than the bytes left.
  bool count(size_t* n, size_t min_bytes) {
    uint64_t raw = 0;
    field(raw);
    if (!ok_ || raw > left_ / min_bytes) return ok_ = false;
    *n = static_cast<size_t>(raw);
    return true;
  }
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

// The layout, written once for both directions: each visit_* takes the object const (from
// encode_rig, for the Writer) or mutable (from decode_rig, for the Reader to fill).
template <class IO, class W>
void visit_weights(IO& io, W& w) {
  io.field(w.offsets);
  io.field(w.influences);
}

template <class IO, class S>
void visit_skeleton(IO& io, S& s) {
  io.field(s.names);
  io.field(s.parents);
  io.field(s.rest_local);
  io.field(s.rest_trs);
  io.field(s.inverse_bind);
  io.field(s.flags);
}

template <class IO, class M>
void visit_element(IO& io, M& m, std::enable_if_t<std::is_same<std::decay_t<M>, Mesh>::value>* = nullptr) {
  io.field(m.name);
  io.field(m.positions);
  io.field(m.normals);
  io.field(m.indices);
  io.field(m.color);
  io.field(m.has_color);
  io.field(m.texture);
  io.field(m.uvs);
  io.field(m.node_to_model);
  visit_weights(io, m.authored);
}

template <class IO, class T>
void visit_element(IO& io, T& t, std::enable_if_t<std::is_same<std::decay_t<T>, Texture>::value>* = nullptr) {
  io.field(t.name);
  io.field(t.width);
  io.field(t.height);
  io.field(t.rgba);
}

template <class IO, class C>
void visit_element(IO& io, C& c, std::enable_if_t<std::is_same<std::decay_t<C>, Clip>::value>* = nullptr) {
  io.field(c.name);
  io.field(c.duration_ticks);
  io.field(c.ticks_per_second_raw);
  io.field(c.ticks_per_second);
  io.field(c.duration_s);
  io.field(c.joints);
  io.field(c.key_times_s);
  io.field(c.translation_values);
  io.field(c.rotation_values);
  io.field(c.scale_values);
  io.field(c.translation_in_tangents);
  io.field(c.translation_out_tangents);
  io.field(c.rotation_in_tangents);
  io.field(c.rotation_out_tangents);
  io.field(c.scale_in_tangents);
  io.field(c.scale_out_tangents);
}

template <class IO, class D>
void visit_element(IO& io, D& d, std::enable_if_t<std::is_same<std::decay_t<D>, Diagnostic>::value>* = nullptr) {
  io.field(d.code);
  io.field(d.message);
}

template <class IO, class T>
void visit_element(IO& io, T& s, std::enable_if_t<std::is_same<std::decay_t<T>, std::string>::value>* = nullptr) {
  io.field(s);
}

template <class IO, class R>
void visit_rig(IO& io, R& rig) {
  io.field(rig.source);
  io.field(rig.source_files);
  visit_skeleton(io, rig.skeleton);
  io.field(rig.meshes);
  io.field(rig.textures);
  io.field(rig.clips);
  io.field(rig.warnings);
}

template <class T>
void Writer::field(const std::vector<T>& v) {
  field(static_cast<uint64_t>(v.size()));
  if constexpr (kRaw<T>) {
    if (!v.empty()) out_->append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  } else {
    for (const T& e : v) visit_element(*this, e);
  }
}

template <class T>
void Counter::field(const std::vector<T>& v) {
  bytes += 8;
  if constexpr (kRaw<T>) {
    bytes += v.size() * sizeof(T);
  } else {
    for (const T& e : v) visit_element(*this, e);
  }
}

template <class T>
void Reader::field(std::vector<T>& v) {
  size_t n = 0;
  // Plain elements take their size; every structured one (string, mesh, texture, clip, warning) at least
  // the 8 bytes of its first count.
  if (!count(&n, kRaw<T> ? sizeof(T) : 8)) return;
  v.resize(n);
  if constexpr (kRaw<T>) {
    if (n) std::memcpy(v.data(), p_, n * sizeof(T));
    take(n * sizeof(T));
  } else {
    for (T& e : v) {
      visit_element(*this, e);
      if (!ok_) return;
    }
  }
}

// Enum fields come back as raw bytes: only values the sampler knows are accepted.
bool enums_known(const Rig& rig) {
  for (const Clip& c : rig.clips)
    for (const JointChannels& ch : c.joints)
      for (const Track* t : {&ch.translation, &ch.rotation, &ch.scale})
        if (static_cast<uint8_t>(t->interpolation) > static_cast<uint8_t>(Interpolation::kCubicSpline) ||
            static_cast<uint8_t>(ch.pre) > static_cast<uint8_t>(Extrapolation::kRepeat) ||
            static_cast<uint8_t>(ch.post) > static_cast<uint8_t>(Extrapolation::kRepeat))
          return false;
  return true;
}

}  // namespace

void encode_rig(const Rig& rig, std::string* out) {
  Counter counted;
  counted.field(kMagic);
  visit_rig(counted, rig);
  out->reserve(out->size() + counted.bytes);
  Writer w(out);
  w.field(kMagic);
  visit_rig(w, rig);
}

bool decode_rig(const std::string& bytes, Rig* out, std::string* error) {
  Reader r(bytes);
  char magic[sizeof kMagic] = {};
  r.field(magic);
  if (!r.ok() || std::memcmp(magic, kMagic, sizeof kMagic) != 0) {
    *error = "not an encoded rig";
    return false;
  }
  Rig rig;
  visit_rig(r, rig);
  if (!r.ok()) {
    *error = "the encoded rig is truncated or inconsistent";
    return false;
  }
  if (r.left() != 0) {
    *error = "the encoded rig has " + std::to_string(r.left()) + " bytes of trailing data";
    return false;
  }
  if (!enums_known(rig)) {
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
