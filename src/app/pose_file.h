#pragma once
// A hand pose as a JSON file (`rigscope render --pose=FILE.json`, the editor's --pose and its
// "save pose"): per joint, by name, a rotation in the joint's own frame on top of the clip's pose.
//
//   {"joints": {"forearm": {"euler_xyz_deg": [0, 0, 45]},
//               "hand":    {"quaternion": [0, 0, 0.3827, 0.9239]}}}
//
// Euler angles are XYZ in degrees (rig/euler.h, as Blender's XYZ Euler); quaternions x, y, z, w.

#include <string>

#include "session/rig_session.h"

namespace app {

// Reads `path` and replaces the hand pose of `session` by the file's rotations (the loaded rig's
// joints, by name; joints the file leaves out have none). Returns "" or one line saying what is wrong (the file cannot
// be read, is not JSON of this form, names a joint the rig lacks, or holds a rotation that is not finite or not of 3 /
// 4 numbers); on failure the session's hand pose is left as it was.
std::string apply_pose_file(const std::string& path, session::RigSession* session);

// The session's hand pose in the form above, the rotations as quaternions (and their Euler
// angles, for people): what "save pose" writes.
std::string pose_file_json(const session::RigSession& session);

}  // namespace app
