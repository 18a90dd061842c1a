#include "vnect/io/vrm_avatar_writer.h"

#include <string>
#include <vector>

#include "vnect/io/gltf_model.h"
#include "vnect/io/mannequin_mesh.h"
#include "vnect/io/skeletal_animation.h"
#include "vnect/io/vrm_humanoid.h"

namespace vnect {
namespace {

tinygltf::Value String(const char* text) { return tinygltf::Value(std::string(text)); }

// VRMC_vrm's meta: who made the model and what others may do with it. The mannequin is generated,
// so everyone may use, change and redistribute it.
tinygltf::Value Meta() {
  tinygltf::Value::Object meta;
  meta["name"] = String("vnect mannequin");
  meta["version"] = String("1");
  meta["authors"] = tinygltf::Value(tinygltf::Value::Array{String("vnect")});
  meta["licenseUrl"] = String("https://vrm.dev/licenses/1.0/");
  meta["avatarPermission"] = String("everyone");
  meta["allowExcessivelyViolentUsage"] = tinygltf::Value(true);
  meta["allowExcessivelySexualUsage"] = tinygltf::Value(false);
  meta["commercialUsage"] = String("corporation");
  meta["allowPoliticalOrReligiousUsage"] = tinygltf::Value(true);
  meta["allowAntisocialOrHateUsage"] = tinygltf::Value(false);
  meta["creditNotation"] = String("unnecessary");
  meta["allowRedistribution"] = tinygltf::Value(true);
  meta["modification"] = String("allowModificationRedistribution");
  return tinygltf::Value(meta);
}

}  // namespace

Status WriteVrmAvatar(const Skeleton& skeleton, std::ostream& out) {
  VNECT_ASSIGN_OR_RETURN(const std::vector<VrmHumanBone> bones,
                         VrmHumanoidOf(skeleton.topology()));
  const GltfRestPose rest = GltfRestPoseOf(skeleton);
  GltfModelBuilder model;
  const GltfJointNodes joints = model.AddSkeleton(skeleton, rest);
  model.AddSkinnedMesh(MannequinMesh(skeleton, rest), joints, rest, "mannequin");
  tinygltf::Value::Object extension;
  extension["specVersion"] = String("1.0");
  extension["meta"] = Meta();
  extension["humanoid"] = VrmHumanoidJson(bones, joints);
  model.AddExtension("VRMC_vrm", tinygltf::Value(extension));
  return model.WriteGlb(out);
}

}  // namespace vnect
