#include "io/export_names.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <functional>
#include <unordered_set>

namespace io {

namespace {

// Ids the glTF writer creates before any node or clip of ours besides the materials
// ("material_M", one per mesh): the skin and the scene; "anim" is what it calls a clip without a
// name.
const char* const kGltfFixedIds[] = {"skin", "defaultScene", "anim"};

std::string material_id(size_t m) {
  return "material_" + std::to_string(m);
}

// Suffixes the glTF writer appends to a name to make an id (Asset::FindUniqueID's second
// argument); a plain "_N" is its counter and the channel index of a clip.
const char* const kGltfIdSuffixes[] = {"view", "accessor", "mesh", "node", "skin", "animation"};

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

bool is_word_suffix(const std::string& s) {
  for (const char* suffix : kGltfIdSuffixes)
    if (s == suffix) return true;
  return false;
}

// True when the glTF writer can make the id `name` from a name before it: NAME_SUFFIX and
// NAME_SUFFIX_N (its Asset::FindUniqueID) for any used or derived NAME, and CLIP_N, the id of
// channel N of an earlier clip CLIP, with anything it derives in turn.
bool derived_from(const std::string& name, const std::unordered_set<std::string>& used,
                  const std::unordered_set<std::string>& clips) {
  const auto source = [&](const std::string& stem) {
    return !stem.empty() && (used.count(stem) || derived_from(stem, used, clips));
  };
  const size_t last = name.rfind('_');
  if (last == std::string::npos || last == 0) return false;
  const std::string tail = name.substr(last + 1), stem = name.substr(0, last);
  if (is_word_suffix(tail)) return source(stem);
  if (!all_digits(tail)) return false;
  if (clips.count(stem)) return true;
  const size_t before = stem.rfind('_');
  return before != std::string::npos && before > 0 && is_word_suffix(stem.substr(before + 1)) &&
         source(stem.substr(0, before));
}

// Gives each wanted name its final form: the first pass keeps every non-empty name whose key is
// still free, the second renames the rest (fallback(i) for empty ones, NAME<separator>K for taken
// ones) against every key taken so far. `taken` says whether a name is in use beyond `keys`.
std::vector<std::string> settle(const std::vector<std::string>& wanted, char separator,
                                const std::function<std::string(size_t)>& fallback,
                                const std::function<std::string(const std::string&)>& key_of,
                                std::unordered_set<std::string>* keys,
                                const std::function<bool(const std::string&)>& taken) {
  std::vector<std::string> out(wanted.size());
  std::vector<bool> settled(wanted.size(), false);
  for (size_t i = 0; i < wanted.size(); ++i) {
    if (wanted[i].empty() || taken(wanted[i])) continue;
    if (keys->insert(key_of(wanted[i])).second) {
      out[i] = wanted[i];
      settled[i] = true;
    }
  }
  for (size_t i = 0; i < wanted.size(); ++i) {
    if (settled[i]) continue;
    const std::string base = wanted[i].empty() ? fallback(i) : wanted[i];
    std::string candidate = base;
    for (size_t k = 1; taken(candidate) || keys->count(key_of(candidate)); ++k)
      candidate = base + separator + std::to_string(k);
    keys->insert(key_of(candidate));
    out[i] = candidate;
  }
  return out;
}

}  // namespace

std::string collada_id(const std::string& name) {
  // The replacement table of Assimp's XMLIDEncode: a character c outside the allowed set becomes
  // kAllowed[c % 66], 66 being the table's size with its terminating zero.
  static const char kAllowed[] = "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_-.";
  if (name.empty()) return name;
  std::string id;
  const char first = name[0];
  if (!((first >= 'A' && first <= 'z') || first == '_')) id += '_';
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 128) {
      id += '\x01';
    } else if (std::strchr(kAllowed, c) != nullptr) {  // NUL included, as in Assimp
      id += c;
    } else {
      id += kAllowed[u % sizeof(kAllowed)];
    }
  }
  return id;
}

ExportNames export_names(const rig::Rig& rig, IdRules rules) {
  ExportNames names;
  const rig::Skeleton& s = rig.skeleton;
  const auto key_of = [rules](const std::string& n) { return rules == IdRules::kCollada ? collada_id(n) : n; };
  std::unordered_set<std::string> node_keys;
  std::unordered_set<std::string> materials;
  for (size_t m = 0; m < std::max<size_t>(rig.meshes.size(), 1); ++m) materials.insert(material_id(m));
  const auto reserved = [&](const std::string& n) { return rules == IdRules::kGltf && materials.count(n) > 0; };

  names.joints = settle(
      s.names, '_', [](size_t j) { return "joint_" + std::to_string(j); }, key_of, &node_keys, reserved);
  names.joint_renamed.resize(s.names.size());
  for (size_t j = 0; j < s.names.size(); ++j) names.joint_renamed[j] = names.joints[j] != s.names[j];

  std::vector<std::string> helpers{"rigscope_root"};
  for (size_t m = 0; m < rig.meshes.size(); ++m) helpers.push_back("mesh_" + std::to_string(m));
  helpers = settle(
      helpers, '_', [](size_t) { return std::string(); }, key_of, &node_keys, reserved);
  names.root = helpers[0];
  names.mesh_nodes.assign(helpers.begin() + 1, helpers.end());

  names.clips.reserve(rig.clips.size());
  for (const rig::Clip& c : rig.clips) names.clips.push_back(c.name);
  if (rules != IdRules::kGltf) return names;

  // Every name the glTF writer has made an id of, or derived ids from, before it creates the
  // clips, which it does without making their ids unique.
  std::unordered_set<std::string> used(std::begin(kGltfFixedIds), std::end(kGltfFixedIds));
  used.insert(materials.begin(), materials.end());
  used.insert(names.joints.begin(), names.joints.end());
  used.insert(helpers.begin(), helpers.end());
  for (const rig::Mesh& m : rig.meshes) used.insert(m.name.empty() ? "mesh" : m.name);  // the writer's fallback
  std::unordered_set<std::string> clip_keys, clips;
  const auto clash = [&](const std::string& n) { return used.count(n) > 0 || derived_from(n, used, clips); };
  // One clip at a time, so that each is checked against the ids of the clips written before it.
  // Renamed clips take NAME-K: NAME_K is what the writer calls channel K of a clip NAME.
  for (size_t c = 0; c < names.clips.size(); ++c) {
    const std::vector<std::string> one = settle(
        {names.clips[c]}, '-', [c](size_t) { return "clip_" + std::to_string(c); }, key_of, &clip_keys, clash);
    names.clips[c] = one[0];
    used.insert(one[0]);
    clips.insert(one[0]);
  }
  return names;
}

}  // namespace io
