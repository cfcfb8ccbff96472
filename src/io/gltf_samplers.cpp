// Interpolation modes and cubic-spline tangents of glTF animation samplers, read from the file.
// The byte layer under it (files, data: URIs, GLB chunks, components) is gltf_bytes.cpp.
//
// What Assimp 5.2.5 (Debian 5.2.5~ds0-1) makes of glTF animations, checked by loading files with
// ReadFile(path, 0) and comparing each aiNodeAnim with the accessor bytes (InterpolationTest and
// hand-made files):
// - STEP: one key per input time with the output value; nothing says it is a step.
// - CUBICSPLINE: the output accessor holds 3 elements per key (in-tangent, value, out-tangent).
//   Assimp makes as many keys as the input accessor has times (not 3x), and key k's value is
//   output element 3k+1, the value; elements 3k and 3k+2, the tangents, are dropped. The key looks
//   exactly like a LINEAR key. In InterpolationTest the translation and scale tangents are all
//   zero, so reading element 3k instead would show; this is what the tests rely on.
// - Key times are input seconds * 1000 at mTicksPerSecond 1000.
// - Clip order: scene->mAnimations[i] is the file's animations[i] for every i, including
//   animations with no channels and weights-only ones (kept with mNumChannels 0). mName is the
//   animation's name, "" when it has none.
// - Channels: one aiNodeAnim per target node, merging that node's translation, rotation and scale
//   channels; their order within a clip is neither file order nor node order (an unordered_map),
//   so match channels by node name, never by position. A path the animation does not target gets
//   one key at time 0 holding the node's rest value (when the node is in the imported tree).
//   A channel with no target.node lands on nodes[0].
// - Node names: the glTF name when it is a non-empty string; otherwise (absent, "", or not a
//   string) "nodes[<index in the nodes array>]". Duplicate names are kept, not made unique, and a
//   real name that looks generated ("nodes_0") is left alone. A name with a NUL byte is kept
//   whole (aiString has a length). Names over 1023 bytes are cut to 1023 in the node tree but
//   leave the channel's mNodeName empty (length 0): such a channel matches no node by name.
// - A .glb names nodes the same way; Assimp refuses a strided bufferView that ends right after
//   its last element (it wants count * byteStride bytes, the spec (count - 1) * byteStride plus
//   one element); this reader follows the spec.
// - "Linear Scale" in InterpolationTest really uses a CUBICSPLINE sampler (a quirk of that
//   sample file), so names are no guide to modes.
//
// This reader trusts nothing: every index, offset, stride and count is checked against the bytes
// actually loaded before anything is read, in 64-bit arithmetic that cannot overflow (JSON integers
// above 2^53 are rejected), and JSON is only looked up through find() and type checks.

#include "io/gltf_samplers.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <map>
#include <utility>

#include <nlohmann/json.hpp>

#include "io/gltf_bytes.h"

namespace io::detail {

namespace {

using Json = nlohmann::json;
using Bytes = std::vector<uint8_t>;

constexpr uint64_t kMaxJsonInteger = uint64_t{1} << 53;
// An accessor without a bufferView is all zeros and costs no bytes in the file; this caps what
// such an accessor may make the reader allocate.
constexpr uint64_t kMaxKeysWithoutBufferView = uint64_t{1} << 20;
// Larger files are not read: a GLB cannot be larger, and no glTF JSON is.
constexpr uint64_t kMaxFileBytes = uint64_t{1} << 32;
constexpr size_t kAssimpMaxNameBytes = 1023;  // aiString::MAXLEN - 1

const Json* find_member(const Json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// A JSON number that is a whole number in [0, 2^53].
bool as_index(const Json& v, uint64_t* out) {
  if (v.is_number_unsigned()) {
    const uint64_t u = v.get<uint64_t>();
    if (u > kMaxJsonInteger) return false;
    *out = u;
    return true;
  }
  if (v.is_number_integer()) return false;  // a negative integer
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (!(d >= 0.0 && d <= static_cast<double>(kMaxJsonInteger)) || d != std::floor(d)) return false;
    *out = static_cast<uint64_t>(d);
    return true;
  }
  return false;
}

struct Buffer {
  Bytes data;
  uint64_t byte_length = 0;  // as declared; data holds at least this many bytes
};

// A resolved accessor: where its elements are and how they are stored.
struct Accessor {
  uint64_t index = 0;
  uint64_t count = 0;
  uint64_t component_type = 0;
  uint32_t components = 0;
  std::string type;
  bool normalized = false;
  bool sparse = false;
  const uint8_t* data = nullptr;  // first element; nullptr when there is no bufferView (all zeros)
  uint64_t stride = 0;            // bytes from one element to the next
};

class Reader {
 public:
  Reader(const Json& doc, std::string folder, const Bytes* glb_bin)
      : doc_(doc), folder_(std::move(folder)), glb_bin_(glb_bin) {}

  const std::string& error() const { return error_; }

  bool read(std::vector<GltfAnimationModes>* out) {
    if (!doc_.is_object()) return fail("the JSON is not an object");
    const Json* asset = find_member(doc_, "asset");
    const Json* version = asset ? find_member(*asset, "version") : nullptr;
    if (!version || !version->is_string()) return fail("asset.version is missing: not a glTF 2.0 file");
    const std::string& v = version->get_ref<const std::string&>();
    if (v.size() < 2 || v[0] != '2' || v[1] != '.') return fail("asset.version is '" + v + "', not 2.x");

    const Json* animations = find_member(doc_, "animations");
    if (!animations) return true;
    if (!animations->is_array()) return fail("animations is not an array");
    for (size_t a = 0; a < animations->size(); ++a) {
      GltfAnimationModes modes;
      if (!read_animation((*animations)[a], a, &modes)) return false;
      out->push_back(std::move(modes));
    }
    return true;
  }

 private:
  bool fail(const std::string& message) {
    error_ = message;
    return false;
  }

  // Reads member `key` of `object` as an index or size; `fallback` when it is absent and not
  // `required`.
  bool integer(const Json& object, const char* key, const std::string& what, bool required, uint64_t fallback,
               uint64_t* out) {
    const Json* v = find_member(object, key);
    if (!v) {
      if (required) return fail(what + " has no " + key);
      *out = fallback;
      return true;
    }
    if (!as_index(*v, out)) return fail(what + ": " + key + " is not a whole number in [0, 2^53]");
    return true;
  }

  // The object at doc.<array>[index], or nullptr (and an error) when there is none.
  const Json* element(const char* array, uint64_t index, const std::string& referrer) {
    const Json* list = find_member(doc_, array);
    if (!list || !list->is_array() || index >= list->size()) {
      fail(referrer + " refers to " + array + "[" + std::to_string(index) + "], which does not exist");
      return nullptr;
    }
    const Json& e = (*list)[static_cast<size_t>(index)];
    if (!e.is_object()) {
      fail(std::string(array) + "[" + std::to_string(index) + "] is not an object");
      return nullptr;
    }
    return &e;
  }

  const Buffer* buffer(uint64_t index, const std::string& referrer) {
    const auto found = buffers_.find(index);
    if (found != buffers_.end()) return &found->second;
    const Json* b = element("buffers", index, referrer);
    if (!b) return nullptr;
    const std::string what = "buffer " + std::to_string(index);
    Buffer loaded;
    if (!integer(*b, "byteLength", what, true, 0, &loaded.byte_length)) return nullptr;
    const Json* uri = find_member(*b, "uri");
    if (!uri) {
      if (index != 0 || !glb_bin_) {
        fail(what + " has no uri and the file has no GLB BIN chunk for it");
        return nullptr;
      }
      loaded.data = *glb_bin_;
    } else {
      if (!uri->is_string()) {
        fail(what + ": uri is not a string");
        return nullptr;
      }
      if (!load_uri(uri->get_ref<const std::string&>(), what, loaded.byte_length, &loaded.data)) return nullptr;
    }
    if (loaded.data.size() < loaded.byte_length) {
      fail(what + " declares " + std::to_string(loaded.byte_length) + " bytes but holds only " +
           std::to_string(loaded.data.size()));
      return nullptr;
    }
    return &buffers_.emplace(index, std::move(loaded)).first->second;
  }

  // Loads a buffer's uri into `out`; of an external file only the first `byte_length` bytes.
  bool load_uri(const std::string& uri, const std::string& what, uint64_t byte_length, Bytes* out) {
    if (uri.size() >= 5 && std::equal(uri.begin(), uri.begin() + 5, "data:", [](char a, char b) {
          return (a >= 'A' && a <= 'Z' ? static_cast<char>(a - 'A' + 'a') : a) == b;
        })) {
      const size_t comma = uri.find(',');
      const std::string base64 = ";base64";
      if (comma == std::string::npos || comma < 5 + base64.size() ||
          uri.compare(comma - base64.size(), base64.size(), base64) != 0)
        return fail(what + ": only base64 data: URIs are supported");
      if (!decode_base64(uri.data() + comma + 1, uri.size() - comma - 1, out))
        return fail(what + ": the data: URI is not valid base64");
      return true;
    }
    const size_t special = uri.find_first_of(":/?#");
    if (special != std::string::npos && special > 0 && uri[special] == ':')
      return fail(what + ": URI scheme of '" + uri + "' is not supported (only data: and relative paths)");
    std::string relative;
    if (uri.empty() || !percent_decode(uri, &relative)) return fail(what + ": uri '" + uri + "' is not a valid path");
    const std::string file = relative[0] == '/' ? relative : folder_ + relative;
    std::string why;
    bool more = false;  // bytes past byteLength are never used
    if (!read_regular_file(file, byte_length, out, &more, &why)) return fail(what + ": " + why);
    return true;
  }

  // Resolves accessor `index` and checks that all its elements lie inside its bufferView and the
  // view inside its buffer.
  bool accessor(uint64_t index, const std::string& referrer, Accessor* a) {
    const Json* acc = element("accessors", index, referrer);
    if (!acc) return false;
    const std::string what = "accessor " + std::to_string(index);
    a->index = index;
    if (!integer(*acc, "componentType", what, true, 0, &a->component_type)) return false;
    const uint64_t component_size = component_bytes(a->component_type);
    if (component_size == 0) return fail(what + ": componentType " + std::to_string(a->component_type) + " is unknown");
    if (!integer(*acc, "count", what, true, 0, &a->count)) return false;
    if (a->count == 0) return fail(what + " has a count of 0");
    const Json* type = find_member(*acc, "type");
    if (!type || !type->is_string()) return fail(what + " has no type");
    a->type = type->get<std::string>();
    a->components = type_components(a->type);
    if (a->components == 0) return fail(what + ": type '" + a->type + "' is unknown");
    if (const Json* normalized = find_member(*acc, "normalized")) {
      if (!normalized->is_boolean()) return fail(what + ": normalized is not a boolean");
      a->normalized = normalized->get<bool>();
    }
    a->sparse = find_member(*acc, "sparse") != nullptr;
    uint64_t accessor_offset = 0;
    if (!integer(*acc, "byteOffset", what, false, 0, &accessor_offset)) return false;
    const uint64_t element_size = component_size * a->components;

    const Json* view_index = find_member(*acc, "bufferView");
    if (!view_index) {
      if (a->count > kMaxKeysWithoutBufferView)
        return fail(what + " has no bufferView and a count of " + std::to_string(a->count) + ", more than " +
                    std::to_string(kMaxKeysWithoutBufferView) + " accepted");
      a->data = nullptr;
      a->stride = element_size;
      return true;
    }
    uint64_t v = 0;
    if (!as_index(*view_index, &v)) return fail(what + ": bufferView is not a whole number");
    const Json* view = element("bufferViews", v, what);
    if (!view) return false;
    const std::string view_what = "bufferView " + std::to_string(v);
    uint64_t buffer_index = 0, view_offset = 0, view_length = 0, stride = 0;
    if (!integer(*view, "buffer", view_what, true, 0, &buffer_index) ||
        !integer(*view, "byteOffset", view_what, false, 0, &view_offset) ||
        !integer(*view, "byteLength", view_what, true, 0, &view_length) ||
        !integer(*view, "byteStride", view_what, false, element_size, &stride))
      return false;
    if (stride < element_size || stride > 252)
      return fail(view_what + ": byteStride " + std::to_string(stride) + " does not fit " + what + "'s " +
                  std::to_string(element_size) + "-byte elements (or exceeds 252)");
    const Buffer* b = buffer(buffer_index, view_what);
    if (!b) return false;
    // All terms are at most 2^61, so these sums cannot overflow 64 bits.
    if (view_offset + view_length > b->byte_length)
      return fail(view_what + " (bytes " + std::to_string(view_offset) + " + " + std::to_string(view_length) +
                  ") runs past the end of buffer " + std::to_string(buffer_index) + " (" +
                  std::to_string(b->byte_length) + " bytes)");
    const uint64_t needed = accessor_offset + (a->count - 1) * stride + element_size;
    if (needed > view_length)
      return fail(what + " needs " + std::to_string(needed) + " bytes of " + view_what + ", which has " +
                  std::to_string(view_length));
    a->data = b->data.data() + view_offset + accessor_offset;
    a->stride = stride;
    return true;
  }

  // Checks that `output` can hold values of channel path `path` ('t', 'r', 's').
  bool check_output(const Accessor& output, char path, const std::string& what) {
    const char* want_type = path == 'r' ? "VEC4" : "VEC3";
    const char* name = path == 't' ? "translation" : path == 'r' ? "rotation" : "scale";
    if (output.type != want_type)
      return fail(what + ": a " + name + " output must be " + want_type + ", accessor " + std::to_string(output.index) +
                  " is " + output.type);
    if (output.component_type == kFloat) return true;
    const bool small_int = output.component_type == kByte || output.component_type == kUnsignedByte ||
                           output.component_type == kShort || output.component_type == kUnsignedShort;
    if (path == 'r' && small_int) {
      if (!output.normalized)
        return fail(what + ": integer rotation output (accessor " + std::to_string(output.index) +
                    ") must be normalized");
      return true;
    }
    return fail(what + ": componentType " + std::to_string(output.component_type) + " of accessor " +
                std::to_string(output.index) + " cannot hold a " + name + " output (only FLOAT" +
                (path == 'r' ? std::string(" or normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT") : std::string()) +
                "; KHR_mesh_quantization is not supported)");
  }

  // Element `i` (< count) of `a` as floats into dst[0..components).
  static void read_element(const Accessor& a, uint64_t i, float* dst) {
    if (!a.data) {
      std::fill(dst, dst + a.components, 0.0f);
      return;
    }
    const uint8_t* p = a.data + i * a.stride;
    const uint64_t size = component_bytes(a.component_type);
    for (uint32_t c = 0; c < a.components; ++c) dst[c] = decode_component(p + c * size, a.component_type);
  }

  static std::string node_name(const Json& node, uint64_t index) {
    const Json* name = find_member(node, "name");
    if (name && name->is_string() && !name->get_ref<const std::string&>().empty()) {
      const std::string& s = name->get_ref<const std::string&>();
      return s.size() > kAssimpMaxNameBytes ? s.substr(0, kAssimpMaxNameBytes) : s;
    }
    return "nodes[" + std::to_string(index) + "]";
  }

  bool read_animation(const Json& anim, size_t index, GltfAnimationModes* modes) {
    const std::string what = "animation " + std::to_string(index);
    if (!anim.is_object()) return fail(what + " is not an object");
    const Json* name = find_member(anim, "name");
    if (name && name->is_string()) modes->name = name->get<std::string>();
    const Json* channels = find_member(anim, "channels");
    if (!channels) return true;
    if (!channels->is_array()) return fail(what + ": channels is not an array");
    const Json* samplers = find_member(anim, "samplers");
    if (samplers && !samplers->is_array()) return fail(what + ": samplers is not an array");
    for (size_t c = 0; c < channels->size(); ++c) {
      const std::string ch_what = what + " channel " + std::to_string(c);
      const Json& channel = (*channels)[c];
      if (!channel.is_object()) return fail(ch_what + " is not an object");
      uint64_t sampler_index = 0;
      if (!integer(channel, "sampler", ch_what, true, 0, &sampler_index)) return false;
      if (!samplers || sampler_index >= samplers->size())
        return fail(ch_what + " refers to sampler " + std::to_string(sampler_index) + ", which does not exist");
      const Json* target = find_member(channel, "target");
      if (!target || !target->is_object()) return fail(ch_what + " has no target");
      const Json* path = find_member(*target, "path");
      if (!path || !path->is_string()) return fail(ch_what + " has no target.path");
      const std::string& p = path->get_ref<const std::string&>();
      char path_char = 0;
      if (p == "translation")
        path_char = 't';
      else if (p == "rotation")
        path_char = 'r';
      else if (p == "scale")
        path_char = 's';
      else
        continue;  // "weights", or a path an extension defines: not a joint channel
      const Json* node_index = find_member(*target, "node");
      if (!node_index) continue;  // the target is defined by an extension
      GltfChannelMode mode;
      mode.path = path_char;
      uint64_t n = 0;
      if (!as_index(*node_index, &n)) return fail(ch_what + ": target.node is not a whole number");
      const Json* node = element("nodes", n, ch_what);
      if (!node) return false;
      if (n > UINT32_MAX) return fail(ch_what + ": target.node is too large");
      mode.node_index = static_cast<uint32_t>(n);
      mode.node_name = node_name(*node, n);
      if (!read_sampler((*samplers)[static_cast<size_t>(sampler_index)], ch_what, &mode)) return false;
      modes->channels.push_back(std::move(mode));
    }
    return true;
  }

  bool read_sampler(const Json& sampler, const std::string& ch_what, GltfChannelMode* mode) {
    if (!sampler.is_object()) return fail(ch_what + ": its sampler is not an object");
    const std::string what = ch_what + "'s sampler";
    const Json* interpolation = find_member(sampler, "interpolation");
    if (interpolation) {
      if (!interpolation->is_string()) return fail(what + ": interpolation is not a string");
      const std::string& s = interpolation->get_ref<const std::string&>();
      if (s == "LINEAR")
        mode->interpolation = rig::Interpolation::kLinear;
      else if (s == "STEP")
        mode->interpolation = rig::Interpolation::kStep;
      else if (s == "CUBICSPLINE")
        mode->interpolation = rig::Interpolation::kCubicSpline;
      else
        return fail(what + ": interpolation '" + s + "' is unknown");
    }
    uint64_t input_index = 0, output_index = 0;
    if (!integer(sampler, "input", what, true, 0, &input_index) ||
        !integer(sampler, "output", what, true, 0, &output_index))
      return false;
    Accessor input, output;
    if (!accessor(input_index, what, &input) || !accessor(output_index, what, &output)) return false;
    if (input.type != "SCALAR" || input.component_type != kFloat)
      return fail(what + ": input accessor " + std::to_string(input_index) + " is not SCALAR FLOAT");
    if (!check_output(output, mode->path, what)) return false;
    if (input.count > UINT32_MAX) return fail(what + " has more than 2^32 keys");
    const bool cubic = mode->interpolation == rig::Interpolation::kCubicSpline;
    const uint64_t expected = cubic ? 3 * input.count : input.count;
    if (output.count != expected)
      return fail(what + ": output accessor " + std::to_string(output_index) + " has " + std::to_string(output.count) +
                  " elements, " + std::to_string(expected) + " expected for " + std::to_string(input.count) +
                  (cubic ? " cubic-spline keys" : " keys"));
    mode->key_count = static_cast<uint32_t>(input.count);
    if (!cubic) return true;
    if (output.sparse)
      return fail(what + ": output accessor " + std::to_string(output_index) + " is sparse, which is not supported");

    const size_t keys = static_cast<size_t>(input.count);
    float in[4], out[4];
    if (mode->path == 'r') {
      mode->rotation_in_tangents.resize(keys);
      mode->rotation_out_tangents.resize(keys);
    } else {
      mode->in_tangents.resize(keys);
      mode->out_tangents.resize(keys);
    }
    for (size_t k = 0; k < keys; ++k) {
      read_element(output, 3 * uint64_t{k}, in);
      read_element(output, 3 * uint64_t{k} + 2, out);
      if (mode->path == 'r') {
        mode->rotation_in_tangents[k] = glm::quat(in[3], in[0], in[1], in[2]);
        mode->rotation_out_tangents[k] = glm::quat(out[3], out[0], out[1], out[2]);
      } else {
        mode->in_tangents[k] = glm::vec3(in[0], in[1], in[2]);
        mode->out_tangents[k] = glm::vec3(out[0], out[1], out[2]);
      }
    }
    return true;
  }

  const Json& doc_;
  std::string folder_;
  const Bytes* glb_bin_;  // nullptr unless the file is a .glb with a BIN chunk
  std::map<uint64_t, Buffer> buffers_;
  std::string error_;
};

bool read_modes(const std::string& path, std::vector<GltfAnimationModes>* out, std::string* error) {
  Bytes file;
  bool more = false;
  if (!read_regular_file(path, kMaxFileBytes, &file, &more, error)) return false;
  if (more) {
    *error = "'" + path + "' is larger than " + std::to_string(kMaxFileBytes) + " bytes";
    return false;
  }
  size_t json_begin = 0, json_size = file.size();
  Bytes bin;
  bool has_bin = false;
  if (file.size() >= 4 && read_u32le(file.data()) == kGlbMagic) {
    if (!split_glb(file, &json_begin, &json_size, &bin, &has_bin, error)) {
      *error = "'" + path + "': " + *error;
      return false;
    }
  }
  Json doc;
  try {
    const char* text = reinterpret_cast<const char*>(file.data()) + json_begin;
    doc = Json::parse(text, text + json_size);
  } catch (const Json::exception& e) {
    *error = "'" + path + "' is not valid JSON: " + e.what();
    return false;
  }
  const size_t slash = path.find_last_of('/');
  Reader reader(doc, slash == std::string::npos ? std::string() : path.substr(0, slash + 1), has_bin ? &bin : nullptr);
  if (!reader.read(out)) {
    *error = "'" + path + "': " + reader.error();
    return false;
  }
  return true;
}

}  // namespace

bool read_gltf_sampler_modes(const std::string& path, std::vector<GltfAnimationModes>* out, std::string* error) {
  if (!out) {
    if (error) *error = "read_gltf_sampler_modes: no output vector";
    return false;
  }
  std::string message;
  std::vector<GltfAnimationModes> modes;
  bool ok = false;
  try {
    ok = read_modes(path, &modes, &message);
  } catch (const std::exception& e) {  // out of memory, or a bug: still no exception leaves here
    message = "'" + path + "': " + e.what();
    ok = false;
  } catch (...) {
    message = "'" + path + "': unexpected failure";
    ok = false;
  }
  if (ok)
    out->swap(modes);
  else
    out->clear();
  if (error) *error = ok ? std::string() : message;
  return ok;
}

}  // namespace io::detail
