#include "io/gltf_interpolation.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string_view>
#include <unordered_map>

#include "io/gltf_samplers.h"
#include "rig/plural.h"

namespace io::detail {

namespace {

bool ends_with(std::string s, const std::string& suffix) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Copies a cubic-spline track's tangents into the clip's tangent arrays, grown to the channel's
// value array (zeros for tracks that are not cubic). A track stored as one value
// (Track::constant) first gets its keys back at the end of the value array, since its tangents
// differ per key; io::load_rig shares the keys again afterwards (rig::share_keys).
template <class T>
void put_tangents(rig::Track* track, const std::vector<T>& in, const std::vector<T>& out, std::vector<T>* values,
                  std::vector<T>* clip_in, std::vector<T>* clip_out) {
  if (track->constant) {
    const T value = (*values)[track->value_index(0)];
    track->values_first = static_cast<uint32_t>(values->size());
    track->constant = 0;
    values->insert(values->end(), track->count, value);
  }
  clip_in->resize(values->size(), T{});
  clip_out->resize(values->size(), T{});
  std::copy(in.begin(), in.end(), clip_in->begin() + track->values_first);
  std::copy(out.begin(), out.end(), clip_out->begin() + track->values_first);
}

// True when the file's text names a STEP or CUBICSPLINE sampler: the quoted JSON strings
// "STEP" / "CUBICSPLINE" (a base64 buffer holds no quote, and a .glb's binary chunk rarely
// holds these twelve bytes; a false match only costs the full read). Files without them are all
// linear, which Assimp already got right, so their JSON is not parsed a second time.
bool mentions(const char* data, size_t size) {
  const std::string_view text(data, size);
  return text.find("\"STEP\"") != std::string_view::npos || text.find("\"CUBICSPLINE\"") != std::string_view::npos;
}

bool mentions_non_linear_sampler(const std::string& path, const std::vector<uint8_t>* bytes) {
  if (bytes) return mentions(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return true;  // let the reader report why
  const std::streamoff size = f.tellg();
  if (size <= 0) return true;
  std::string text(static_cast<size_t>(size), '\0');
  f.seekg(0);
  if (!f.read(text.data(), size)) return true;
  return mentions(text.data(), text.size());
}

}  // namespace

bool looks_like_gltf(const std::string& path) {
  return ends_with(path, ".gltf") || ends_with(path, ".glb");
}

bool restore_gltf_interpolation(const std::string& path, const std::vector<uint8_t>* file_bytes, rig::Rig* r) {
  if (r->clips.empty() || !mentions_non_linear_sampler(path, file_bytes)) return false;
  std::vector<GltfAnimationModes> modes;
  std::string error;
  if (!read_gltf_sampler_modes(path, &modes, &error)) {
    if (!r->clips.empty())
      r->warnings.push_back(
          {"gltf.modes", "cannot read the glTF interpolation modes (" + error + "): every channel is shown as linear"});
    return false;
  }
  std::unordered_map<std::string, int> joint_by_name;  // load-time only
  for (int j = r->skeleton.joint_count(); j-- > 0;) joint_by_name[r->skeleton.names[j]] = j;

  size_t steps = 0, cubics = 0, mismatched = 0;
  const size_t clips = std::min(modes.size(), r->clips.size());
  for (size_t c = 0; c < clips; ++c) {
    rig::Clip& clip = r->clips[c];
    for (const GltfChannelMode& m : modes[c].channels) {
      if (m.interpolation == rig::Interpolation::kLinear) continue;
      auto it = joint_by_name.find(m.node_name);
      if (it == joint_by_name.end()) {
        ++mismatched;
        continue;
      }
      rig::JointChannels& jc = clip.joints[static_cast<size_t>(it->second)];
      rig::Track& track = m.path == 't' ? jc.translation : m.path == 'r' ? jc.rotation : jc.scale;
      const bool cubic = m.interpolation == rig::Interpolation::kCubicSpline;
      const size_t tangents = m.path == 'r' ? m.rotation_in_tangents.size() : m.in_tangents.size();
      if (track.count != m.key_count || (cubic && tangents != m.key_count)) {
        ++mismatched;
        continue;
      }
      track.interpolation = m.interpolation;
      if (!cubic) {
        ++steps;
        continue;
      }
      ++cubics;
      if (m.path == 't') {
        put_tangents(&track, m.in_tangents, m.out_tangents, &clip.translation_values, &clip.translation_in_tangents,
                     &clip.translation_out_tangents);
      } else if (m.path == 'r') {
        put_tangents(&track, m.rotation_in_tangents, m.rotation_out_tangents, &clip.rotation_values,
                     &clip.rotation_in_tangents, &clip.rotation_out_tangents);
      } else {
        put_tangents(&track, m.in_tangents, m.out_tangents, &clip.scale_values, &clip.scale_in_tangents,
                     &clip.scale_out_tangents);
      }
    }
  }
  if (steps + cubics > 0)
    r->warnings.push_back({"clip.interpolation", std::to_string(steps) + " STEP and " + std::to_string(cubics) +
                                                     " CUBICSPLINE " +
                                                     rig::plural(steps + cubics, "channel", "channels") +
                                                     " restored from the glTF file "
                                                     "(Assimp reports every channel as linear)"});
  if (mismatched > 0)
    r->warnings.push_back(
        {"gltf.modes", rig::counted(mismatched, "STEP or CUBICSPLINE channel does", "STEP or CUBICSPLINE channels do") +
                           " not match the keys Assimp gave: shown as linear"});
  return cubics > 0;
}

}  // namespace io::detail
