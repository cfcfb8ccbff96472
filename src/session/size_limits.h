#pragma once
// The sizes given up front on the command line, and their limits: synthetic rigs
// ("synthetic:VERTICESxJOINTS") and images ("--resolution", "--window-size"). A size over a limit
// is refused before any work, so that every command on the largest accepted size ends within about
// a minute and a few GiB on a 2-core, 24 GiB machine. README.md lists the same numbers.
//
// What a model file holds is bounded where the data is defined, since the import child's
// converter (io/) and the codec's check (rig/) apply those limits and neither may include this
// layer: textures in rig/texture.h, rig::kMaxTextureSide (8192 pixels a side: 256 MiB of RGBA,
// within every GL 3.3 driver's texture size; a 8192 x 8192 JPEG decodes in about a second here)
// and rig::kMaxTextureBytesPerRig (1 GiB for all of a model's textures, which cross the import
// pipe and are kept beside their GPU copy).

#include <cstddef>
#include <cstdint>
#include <string>

namespace session {

// Most vertices a synthetic rig may ask for. Measured on 1,000,000 (RelWithDebInfo, 2 cores,
// other builds running): inspect 2 s, weights 4 s and 0.7 GB, render at 8192 x 8192 15 s and
// 1.7 GB, export 1 to 30 s except glTF (see kMaxSyntheticVerticesPerBone), the editor 4 s.
inline constexpr uint64_t kMaxSyntheticVertices = 1000000;

// Most joints a synthetic rig may have (at least 2). Assimp's Collada exporter spends time that
// grows faster than the square of the joint count: 1,000,000 vertices on 2048 joints exported
// to .dae in 9 s, on 4096 in 29 to 61 s, on 16384 not within 4 minutes. The nearest-joint search
// (vertices x joints, for both computed schemes) takes 2 s at 1,000,000 x 4096.
inline constexpr int kMinSyntheticJoints = 2;
inline constexpr int kMaxSyntheticJoints = 4096;

// Most vertices per bone (a synthetic rig has JOINTS - 1 bones). Assimp's glTF exporter spends
// time that grows with vertices times vertices per bone: 200,000 vertices on 1 bone took 27 s,
// 1,000,000 on 62 bones (16129 a bone) 61 to 86 s, and 1,000,000 on 1 bone would take about 10
// minutes.
inline constexpr uint64_t kMaxSyntheticVerticesPerBone = 16384;

// Most pixels per side of a rendered image or the editor's window (the side the command line
// always allowed), so that a long thin image such as 16384 x 4096 still renders.
inline constexpr int kMaxImageSide = 16384;

// Most pixels of one image or window, as many as a square of kMaxImageSquareSide: llvmpipe's
// colour and depth buffers, the readback and the PNG encoder's filtered copy are each about 4
// bytes a pixel. 8192 x 8192 rendered in 8 s and 1.2 GB; 16384 x 16384 took 39 s and 4.3 GB.
inline constexpr int kMaxImageSquareSide = 8192;
inline constexpr uint64_t kMaxImagePixels = uint64_t{kMaxImageSquareSide} * kMaxImageSquareSide;

// A synthetic rig's requested size.
struct SyntheticSize {
  size_t vertices = 0;  // approximate, see rig::SyntheticRigSpec
  int joints = 0;
};

// Parses "VERTICESxJOINTS" (decimal digits, the text after "synthetic:") into `out` and checks it
// against the limits above. Returns an empty string on success; otherwise one sentence that says
// what is wrong and names every limit, and `out` is left alone.
std::string parse_synthetic_size(const std::string& text, SyntheticSize* out);

// Parses "W,H" (decimal digits, spaces allowed around each) for the option `option` (its name,
// for the message) and checks both sides against kMaxImageSide and their product against
// kMaxImagePixels. Returns an empty string and sets *width, *height on success; otherwise one
// sentence naming the option, the limits and the text given, and leaves both alone.
std::string parse_image_size(const std::string& option, const std::string& text, int* width, int* height);

}  // namespace session
