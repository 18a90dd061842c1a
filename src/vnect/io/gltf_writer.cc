#include "vnect/io/gltf_writer.h"

#include "vnect/io/gltf_model.h"
#include "vnect/io/mannequin_mesh.h"

namespace vnect {

Status WriteGltfAnimation(const Skeleton& skeleton, const SkeletalAnimation& animation,
                          std::ostream& out) {
  VNECT_RETURN_IF_ERROR(CheckAnimationFits(skeleton, animation));
  const GltfRestPose rest = GltfRestPoseOf(skeleton);
  GltfModelBuilder model;
  const GltfJointNodes joints = model.AddSkeleton(skeleton, rest);
  model.AddSkinnedMesh(MannequinMesh(skeleton, rest), joints, rest, "mannequin");
  model.AddAnimation(animation, joints, "motion");
  return model.WriteGlb(out);
}

}  // namespace vnect
