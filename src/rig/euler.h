#pragma once
// Euler angles for reading and typing rotations: XYZ order in degrees, as Blender's "XYZ Euler"
// mode, the rotation about X applied first, then Y, then Z (R = Rz * Ry * Rx, axes fixed).

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rig {

// Returns the XYZ Euler angles in degrees of unit quaternion `q`: x and z in [-180, 180], y in
// [-90, 90]. At y = +-90 (gimbal lock) x and z are not unique; the pair returned still composes
// back to `q`. A quaternion that is not unit is read as its normalised rotation; a non-finite one
// gives non-finite angles.
glm::vec3 euler_xyz_degrees(const glm::quat& q);

// Returns the unit quaternion of XYZ Euler angles `degrees` (R = Rz * Ry * Rx).
glm::quat quat_from_euler_xyz_degrees(const glm::vec3& degrees);

}  // namespace rig
