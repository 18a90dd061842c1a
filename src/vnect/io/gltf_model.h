#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "vnect/core/status.h"
#include "vnect/io/mannequin_mesh.h"
#include "vnect/io/skeletal_animation.h"
#include "vnect/skeleton/skeleton.h"

namespace vnect {

// The nodes of a skeleton's joints in a model.
struct GltfJointNodes {
  std::vector<int> nodes;  // Index = joint id.
  int root = -1;           // The root joint's node.
};

// The parts every glTF-based file of the project is made of (the glTF mannequin, the VRM avatar,
// the VRM Animation, docs/animation_formats.md), added to one tinygltf model with one binary
// buffer and one scene, written as binary glTF 2.0 (.glb). Thread-compatible.
class GltfModelBuilder {
 public:
  GltfModelBuilder();

  // The skeleton's joints as nodes named by the topology's joint names, translated by `rest`'s
  // offsets (the root by rest.root_m), with no rotation: the rest pose. The root joins the scene.
  GltfJointNodes AddSkeleton(const Skeleton& skeleton, const GltfRestPose& rest);
  // `mesh` as a mesh skinned to `joints` (a skin whose joint i is joint id i, its inverse bind
  // matrices those of `rest`), with a plain grey material, in a node of the scene.
  void AddSkinnedMesh(const SkinnedMesh& mesh, const GltfJointNodes& joints,
                      const GltfRestPose& rest, const std::string& name);
  // One animation: a key per frame at the animation's rate (linear interpolation), the root's
  // translation and every joint's rotation.
  void AddAnimation(const SkeletalAnimation& animation, const GltfJointNodes& joints,
                    const std::string& name);
  // Declares a model-level extension (e.g. VRMC_vrm) with its JSON object.
  void AddExtension(const std::string& name, tinygltf::Value value);

  // Writes the model as .glb. Call once.
  Status WriteGlb(std::ostream& out);

 private:
  // Appends `bytes` bytes at `data` to the buffer as a buffer view (4-byte aligned); returns it.
  int AddBufferView(const void* data, size_t bytes, int target);
  // An accessor over a new buffer view.
  int AddAccessor(const void* data, size_t count, int component_type, int type, int target,
                  std::vector<double> min = {}, std::vector<double> max = {});

  tinygltf::Model model_;
};

}  // namespace vnect
