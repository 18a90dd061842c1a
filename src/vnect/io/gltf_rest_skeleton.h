#pragma once

#include <string>

#include "vnect/core/status.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The skeleton whose rest pose a binary glTF that vnect wrote holds (`--gltf`, `--vrma`,
// `vnect avatar`: the joints' nodes, named by the topology's joint names, translated by their rest
// offsets with no rotation, io/skeletal_animation.h): the body's 21 joints, with the fingers' 40
// when the file has them (skeleton/hand_topology.h). So `vnect avatar --skeleton-of run.vrma`
// builds the avatar with the run's calibrated proportions. Fails, naming the file and the node,
// on a file that cannot be read as .glb or whose nodes are not such a rest pose.
StatusOr<Skeleton> ReadGltfRestSkeleton(const std::string& path);

}  // namespace vnect
