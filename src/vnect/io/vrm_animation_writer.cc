#include "vnect/io/vrm_animation_writer.h"

#include <vector>

#include "vnect/io/gltf_model.h"
#include "vnect/io/vrm_humanoid.h"

namespace vnect {

Status WriteVrmAnimation(const Skeleton& skeleton, const SkeletalAnimation& animation,
                         std::ostream& out) {
  VNECT_RETURN_IF_ERROR(CheckAnimationFits(skeleton, animation));
  VNECT_ASSIGN_OR_RETURN(const std::vector<VrmHumanBone> bones,
                         VrmHumanoidOf(skeleton.topology()));
  GltfModelBuilder model;
  const GltfJointNodes joints = model.AddSkeleton(skeleton, GltfRestPoseOf(skeleton));
  model.AddAnimation(animation, joints, "motion");
  tinygltf::Value::Object extension;
  extension["specVersion"] = tinygltf::Value(std::string("1.0"));
  extension["humanoid"] = VrmHumanoidJson(bones, joints);
  model.AddExtension("VRMC_vrm_animation", tinygltf::Value(extension));
  return model.WriteGlb(out);
}

}  // namespace vnect
