#include "session/size_limits.h"

#include <charconv>
#include <limits>
#include <string_view>

namespace session {

namespace {

// Reads a whole field of decimal digits, with spaces around it when `spaces` is set. A number
// too large for 64 bits reads as the largest value, which every limit refuses.
bool read_count(std::string_view field, bool spaces, uint64_t* out) {
  if (spaces) {
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
  }
  if (field.empty()) return false;
  for (char c : field)
    if (c < '0' || c > '9') return false;  // no sign, no base prefix, nothing after the digits
  const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), *out);
  if (error == std::errc::result_out_of_range) *out = std::numeric_limits<uint64_t>::max();
  return end == field.data() + field.size();
}

std::string synthetic_limits() {
  return "synthetic:VERTICESxJOINTS takes 1.." + std::to_string(kMaxSyntheticVertices) + " vertices, " +
         std::to_string(kMinSyntheticJoints) + ".." + std::to_string(kMaxSyntheticJoints) + " joints and at most " +
         std::to_string(kMaxSyntheticVerticesPerBone) + " vertices per bone (JOINTS - 1 bones)";
}

}  // namespace

std::string parse_synthetic_size(const std::string& text, SyntheticSize* out) {
  const size_t x = text.find('x');
  uint64_t vertices = 0, joints = 0;
  if (x == std::string::npos || !read_count(std::string_view(text).substr(0, x), false, &vertices) ||
      !read_count(std::string_view(text).substr(x + 1), false, &joints))
    return "'" + text + "' is not VERTICESxJOINTS: " + synthetic_limits();
  const std::string vertices_text = text.substr(0, x), joints_text = text.substr(x + 1);
  if (vertices < 1) return "a rig needs at least 1 vertex: " + synthetic_limits();
  if (vertices > kMaxSyntheticVertices)
    return vertices_text + " vertices is over the limit of " + std::to_string(kMaxSyntheticVertices) + ": " +
           synthetic_limits();
  if (joints < static_cast<uint64_t>(kMinSyntheticJoints))
    return "a rig needs at least " + std::to_string(kMinSyntheticJoints) + " joints: " + synthetic_limits();
  if (joints > static_cast<uint64_t>(kMaxSyntheticJoints))
    return joints_text + " joints is over the limit of " + std::to_string(kMaxSyntheticJoints) + ": " +
           synthetic_limits();
  const uint64_t bones = joints - 1;
  if (vertices > kMaxSyntheticVerticesPerBone * bones)
    return vertices_text + " vertices on " + std::to_string(bones) + (bones == 1 ? " bone" : " bones") +
           " is over the limit of " + std::to_string(kMaxSyntheticVerticesPerBone) + " per bone: " + synthetic_limits();
  out->vertices = static_cast<size_t>(vertices);
  out->joints = static_cast<int>(joints);
  return {};
}

std::string parse_image_size(const std::string& option, const std::string& text, int* width, int* height) {
  const std::string limits = option + " takes W,H with each side 1.." + std::to_string(kMaxImageSide) +
                             " pixels and W x H at most " + std::to_string(kMaxImagePixels) + " pixels (" +
                             std::to_string(kMaxImageSquareSide) + " x " + std::to_string(kMaxImageSquareSide) + ")";
  const size_t comma = text.find(',');
  uint64_t w = 0, h = 0;
  if (comma == std::string::npos || !read_count(std::string_view(text).substr(0, comma), true, &w) ||
      !read_count(std::string_view(text).substr(comma + 1), true, &h) || w < 1 || h < 1 ||
      w > static_cast<uint64_t>(kMaxImageSide) || h > static_cast<uint64_t>(kMaxImageSide))
    return limits + ", not '" + text + "'";
  if (w * h > kMaxImagePixels) return limits + ", not '" + text + "' (" + std::to_string(w * h) + " pixels)";
  *width = static_cast<int>(w);
  *height = static_cast<int>(h);
  return {};
}

}  // namespace session
