#pragma once

#include <ostream>

#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The project's mannequin (io/mannequin_mesh.h) as a VRM 1.0 model (`vnect avatar`, the glTF
// extension VRMC_vrm, docs/animation_formats.md): the skeleton's joints as nodes in VRM's rest pose
// (T-pose facing +Z, Y up, metres, feet on y = 0, no node rotation), the mesh skinned to them, the
// humanoid bones of io/vrm_humanoid.h and the meta VRM requires (name, authors, the VRM Public
// License 1.0). Fails when the skeleton lacks a bone VRM requires.
Status WriteVrmAvatar(const Skeleton& skeleton, std::ostream& out);

}  // namespace vnect
