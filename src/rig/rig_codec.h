#pragma once
// A rig as one flat byte string and back: how the import child process (session/isolated_load.h)
// hands its converted rig to the editor or CLI. Native byte order and float layout: the bytes
// never leave the machine that wrote them.

#include <string>

#include "rig/rig.h"

namespace rig {

// Appends the whole rig (source, skeleton, meshes, textures, clips, warnings) to `out`.
void encode_rig(const Rig& rig, std::string* out);

// Rebuilds a rig from encode_rig's bytes. Returns false, with a reason in `error` and `out`
// unspecified, when the bytes are truncated, carry trailing data, announce more elements than
// they hold, or decode to a rig that rig::validate rejects. Never reads past `bytes`.
bool decode_rig(const std::string& bytes, Rig* out, std::string* error);

}  // namespace rig
