#pragma once

#include <ostream>

#include "vnect/core/status.h"
#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The motion as binary glTF 2.0 (`--gltf out.glb`, docs/animation_formats.md): the skeleton as
// nodes named by its joint names (pelvis, r_hip, …) at their rest offsets, the project's mannequin
// (io/mannequin_mesh.h) skinned to them, and one animation "motion" with a key per frame (the
// pelvis' translation, every joint's rotation). glTF's frame: Y up, metres, right-handed, the floor
// frame (io/skeletal_animation.h). `skeleton`: the one the poses were fitted with, of the
// animation's topology.
Status WriteGltfAnimation(const Skeleton& skeleton, const SkeletalAnimation& animation,
                          std::ostream& out);

}  // namespace vnect
