#pragma once
// Repairing the Collada that Assimp 5.2.5 writes. Its writer names an animation channel's
// <source>, <float_array> and <sampler> elements after the node alone (NODE_matrix-input, ...),
// so two clips that animate one node write the same ids twice, and a reader that looks them up
// (Assimp's own) plays every clip with the keys of one of them (Testwuson's three clips read
// back with the zero-length bind pose's keys). No Assimp type appears in this header.

#include <string>

namespace io::detail {

// Returns `xml` with every id inside the second and later <animation> elements, and every
// reference to one (source="#ID"), given the suffix "-clipN" (N the element's index from 0), so
// that each clip's ids are its own. The first clip's ids, channel targets and everything outside
// <animation> elements are left as they are.
std::string separate_collada_clip_ids(const std::string& xml);

}  // namespace io::detail
