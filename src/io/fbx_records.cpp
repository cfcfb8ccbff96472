#include "io/fbx_records.h"

#include <cstring>

namespace io::detail {

namespace {

constexpr char kMagic[] = "Kaydara FBX Binary  ";  // then '\0', 0x1a, 0x00
constexpr size_t kHeaderBytes = 27;

class Reader {
 public:
  Reader(const std::string& bytes, bool wide) : bytes_(bytes), field_(wide ? 8 : 4) {}

  uint64_t field(size_t at) const {
    uint64_t v = 0;
    std::memcpy(&v, bytes_.data() + at, field_);  // little-endian, as FBX and x86
    return v;
  }

  size_t head_bytes() const { return 3 * field_ + 1; }  // also the size of a null record

  bool is_null(size_t at, size_t end) const {
    if (at + head_bytes() > end) return false;
    for (size_t k = 0; k < head_bytes(); ++k)
      if (bytes_[at + k] != '\0') return false;
    return true;
  }

  // Reads records from `at` until `end` or a null record (skipped); *stop gets where reading
  // stopped. At the top level a record that does not fit ends the list (the footer).
  std::string list(size_t at, size_t end, bool top, std::vector<FbxRecord>* out, size_t* stop) const {
    while (at < end) {
      if (is_null(at, end)) {
        *stop = at + head_bytes();
        return {};
      }
      const bool head_fits = at + head_bytes() <= end;
      const uint64_t record_end = head_fits ? field(at) : 0;
      const uint64_t properties_bytes = head_fits ? field(at + 2 * field_) : 0;
      const size_t name_bytes = head_fits ? static_cast<unsigned char>(bytes_[at + head_bytes() - 1]) : 0;
      const uint64_t properties_at = at + head_bytes() + name_bytes;
      if (!head_fits || record_end <= at || record_end > end || properties_at > record_end ||
          properties_bytes > record_end - properties_at) {
        if (top) break;
        return "a record at byte " + std::to_string(at) + " ends outside the record that holds it";
      }
      FbxRecord r;
      r.property_count = field(at + field_);
      r.name = bytes_.substr(at + head_bytes(), name_bytes);
      r.properties = bytes_.substr(static_cast<size_t>(properties_at), static_cast<size_t>(properties_bytes));
      const size_t nested = static_cast<size_t>(properties_at + properties_bytes);
      if (nested < record_end) {
        size_t ignored = 0;
        if (std::string e = list(nested, static_cast<size_t>(record_end), false, &r.children, &ignored); !e.empty())
          return e;
      }
      out->push_back(std::move(r));
      at = static_cast<size_t>(record_end);
    }
    *stop = at;
    return {};
  }

 private:
  const std::string& bytes_;
  size_t field_;
};

bool always_scoped(const std::string& name) {
  return name == "AnimationStack" || name == "AnimationLayer";
}

class Writer {
 public:
  explicit Writer(bool wide) : field_(wide ? 8 : 4) {}

  void put_field(uint64_t v) {
    char b[8];
    std::memcpy(b, &v, sizeof v);
    out.append(b, field_);
  }
  void put_null() { out.append(3 * field_ + 1, '\0'); }

  void record(const FbxRecord& r) {
    const size_t start = out.size();
    put_field(0);  // the end offset, known once the record is written
    put_field(r.property_count);
    put_field(r.properties.size());
    out += static_cast<char>(r.name.size());
    out += r.name;
    out += r.properties;
    for (const FbxRecord& c : r.children) record(c);
    if (!r.children.empty() || r.property_count == 0 || always_scoped(r.name)) put_null();
    const uint64_t end = out.size();
    std::memcpy(&out[start], &end, field_);
  }

  std::string out;

 private:
  size_t field_;
};

}  // namespace

std::string read_fbx(const std::string& bytes, FbxFile* file) {
  if (bytes.size() < kHeaderBytes || bytes.compare(0, sizeof kMagic - 1, kMagic) != 0) return "not a binary FBX file";
  std::memcpy(&file->version, bytes.data() + 23, sizeof file->version);
  file->header = bytes.substr(0, kHeaderBytes);
  file->records.clear();
  const Reader reader(bytes, file->version >= 7500);
  size_t stop = 0;
  if (std::string e = reader.list(kHeaderBytes, bytes.size(), true, &file->records, &stop); !e.empty()) return e;
  file->footer = bytes.substr(stop);
  return {};
}

std::string write_fbx(const FbxFile& file) {
  Writer w(file.version >= 7500);
  w.out = file.header;
  for (const FbxRecord& r : file.records) w.record(r);
  w.put_null();
  w.out += file.footer;
  return w.out;
}

bool split_properties(const std::string& p, std::vector<FbxProperty>* out) {
  out->clear();
  auto word = [&p](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, p.data() + at, sizeof v);
    return v;
  };
  for (size_t at = 0; at < p.size();) {
    FbxProperty prop;
    prop.type = p[at++];
    const char t = prop.type;
    const size_t fixed = t == 'C' ? 1 : t == 'Y' ? 2 : (t == 'I' || t == 'F') ? 4 : (t == 'D' || t == 'L') ? 8 : 0;
    if (fixed > 0) {
      prop.at = at;
      prop.size = fixed;
    } else if (prop.type == 'S' || prop.type == 'R') {
      if (at + 4 > p.size()) return false;
      prop.size = word(at);
      prop.at = at + 4;
    } else if (prop.type == 'f' || prop.type == 'd' || prop.type == 'l' || prop.type == 'i' || prop.type == 'b') {
      if (at + 12 > p.size()) return false;
      prop.count = word(at);
      prop.encoding = word(at + 4);
      prop.size = word(at + 8);
      prop.at = at + 12;
    } else {
      return false;
    }
    if (prop.at + prop.size > p.size()) return false;
    at = prop.at + prop.size;
    out->push_back(prop);
  }
  return true;
}

}  // namespace io::detail
