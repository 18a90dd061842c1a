#include "vnect/io/gltf_model.h"

#include <array>
#include <limits>
#include <utility>

namespace vnect {
namespace {

std::vector<double> Vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// Per-component bounds of points (glTF requires them on POSITION accessors).
std::pair<std::vector<double>, std::vector<double>> Bounds(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  Eigen::Vector3f hi = -lo;
  for (const Eigen::Vector3f& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {Vec3(lo.cast<double>()), Vec3(hi.cast<double>())};
}

}  // namespace

GltfModelBuilder::GltfModelBuilder() {
  model_.asset.version = "2.0";
  model_.asset.generator = "vnect";
  model_.buffers.emplace_back();
  model_.scenes.emplace_back();
  model_.defaultScene = 0;
}

int GltfModelBuilder::AddBufferView(const void* data, size_t bytes, int target) {
  std::vector<unsigned char>& buffer = model_.buffers[0].data;
  buffer.resize((buffer.size() + 3) / 4 * 4, 0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* begin = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), begin, begin + bytes);
  model_.bufferViews.push_back(view);
  return static_cast<int>(model_.bufferViews.size()) - 1;
}

int GltfModelBuilder::AddAccessor(const void* data, size_t count, int component_type, int type,
                                  int target, std::vector<double> min, std::vector<double> max) {
  const size_t bytes = count * tinygltf::GetComponentSizeInBytes(component_type) *
                       tinygltf::GetNumComponentsInType(type);
  tinygltf::Accessor accessor;
  accessor.bufferView = AddBufferView(data, bytes, target);
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model_.accessors.push_back(accessor);
  return static_cast<int>(model_.accessors.size()) - 1;
}

GltfJointNodes GltfModelBuilder::AddSkeleton(const Skeleton& skeleton, const GltfRestPose& rest) {
  const SkeletonTopology& topology = skeleton.topology();
  const int first = static_cast<int>(model_.nodes.size());
  GltfJointNodes joints;
  for (int j = 0; j < topology.num_joints(); ++j) {
    joints.nodes.push_back(first + j);
    tinygltf::Node node;
    node.name = topology.name(j);
    node.translation = Vec3(j == topology.root() ? rest.root_m : rest.offsets_m[j]);
    for (const int child : topology.children(j)) node.children.push_back(first + child);
    model_.nodes.push_back(node);
  }
  joints.root = first + topology.root();
  model_.scenes[0].nodes.push_back(joints.root);
  return joints;
}

void GltfModelBuilder::AddSkinnedMesh(const SkinnedMesh& mesh, const GltfJointNodes& joints,
                                      const GltfRestPose& rest, const std::string& name) {
  // Each vertex on one joint with weight 1 (JOINTS_0 / WEIGHTS_0 hold four).
  std::vector<std::array<uint16_t, 4>> vertex_joints;
  std::vector<std::array<float, 4>> weights;
  for (const uint16_t joint : mesh.joints) {
    vertex_joints.push_back({joint, 0, 0, 0});
    weights.push_back({1.0f, 0.0f, 0.0f, 0.0f});
  }
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const auto [lo, hi] = Bounds(mesh.positions);
  primitive.attributes["POSITION"] =
      AddAccessor(mesh.positions.data(), mesh.positions.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER, lo, hi);
  primitive.attributes["NORMAL"] =
      AddAccessor(mesh.normals.data(), mesh.normals.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["JOINTS_0"] =
      AddAccessor(vertex_joints.data(), vertex_joints.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                  TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] =
      AddAccessor(weights.data(), weights.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices =
      AddAccessor(mesh.indices.data(), mesh.indices.size(), TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                  TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

  tinygltf::Material material;
  material.name = "mannequin";
  material.pbrMetallicRoughness.baseColorFactor = {0.72, 0.74, 0.78, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model_.materials.push_back(material);
  primitive.material = static_cast<int>(model_.materials.size()) - 1;

  tinygltf::Mesh gltf_mesh;
  gltf_mesh.name = name;
  gltf_mesh.primitives.push_back(primitive);
  model_.meshes.push_back(gltf_mesh);

  // The rest pose has no rotations: each inverse bind matrix undoes its joint's rest position
  // (column-major 4×4).
  std::vector<float> inverse_binds;
  for (const Eigen::Vector3d& p : rest.positions_m) {
    const std::array<float, 16> m = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, static_cast<float>(-p.x()),
                                     static_cast<float>(-p.y()), static_cast<float>(-p.z()), 1};
    inverse_binds.insert(inverse_binds.end(), m.begin(), m.end());
  }
  tinygltf::Skin skin;
  skin.name = name;
  skin.joints = joints.nodes;
  skin.skeleton = joints.root;
  skin.inverseBindMatrices =
      AddAccessor(inverse_binds.data(), rest.positions_m.size(), TINYGLTF_COMPONENT_TYPE_FLOAT,
                  TINYGLTF_TYPE_MAT4, -1);
  model_.skins.push_back(skin);

  tinygltf::Node node;
  node.name = name;
  node.mesh = static_cast<int>(model_.meshes.size()) - 1;
  node.skin = static_cast<int>(model_.skins.size()) - 1;
  model_.nodes.push_back(node);
  model_.scenes[0].nodes.push_back(static_cast<int>(model_.nodes.size()) - 1);
}

void GltfModelBuilder::AddAnimation(const SkeletalAnimation& animation,
                                    const GltfJointNodes& joints, const std::string& name) {
  const int frames = animation.frames();
  std::vector<float> times(frames);
  for (int f = 0; f < frames; ++f) times[f] = static_cast<float>(f * animation.frame_time_s);
  const int input = AddAccessor(times.data(), frames, TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_SCALAR, -1, {times.front()}, {times.back()});
  tinygltf::Animation gltf_animation;
  gltf_animation.name = name;
  auto add_channel = [&](int node, const char* path, int output) {
    tinygltf::AnimationSampler sampler;
    sampler.input = input;
    sampler.output = output;
    sampler.interpolation = "LINEAR";
    gltf_animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(gltf_animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    gltf_animation.channels.push_back(channel);
  };
  std::vector<float> translations;
  for (const Eigen::Vector3f& t : animation.root_translation_m) {
    translations.insert(translations.end(), {t.x(), t.y(), t.z()});
  }
  add_channel(joints.root, "translation",
              AddAccessor(translations.data(), frames, TINYGLTF_COMPONENT_TYPE_FLOAT,
                          TINYGLTF_TYPE_VEC3, -1));
  for (int j = 0; j < animation.num_joints; ++j) {
    std::vector<float> rotations;  // glTF's order: x, y, z, w.
    for (int f = 0; f < frames; ++f) {
      const Eigen::Quaternionf& q = animation.rotations[f * animation.num_joints + j];
      rotations.insert(rotations.end(), {q.x(), q.y(), q.z(), q.w()});
    }
    add_channel(joints.nodes[j], "rotation",
                AddAccessor(rotations.data(), frames, TINYGLTF_COMPONENT_TYPE_FLOAT,
                            TINYGLTF_TYPE_VEC4, -1));
  }
  model_.animations.push_back(gltf_animation);
}

void GltfModelBuilder::AddExtension(const std::string& name, tinygltf::Value value) {
  model_.extensions[name] = std::move(value);
  model_.extensionsUsed.push_back(name);
}

Status GltfModelBuilder::WriteGlb(std::ostream& out) {
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model_, out, /*prettyPrint=*/false, /*writeBinary=*/true) ||
      !out) {
    return DataLossError("writing the glTF binary failed");
  }
  return OkStatus();
}

}  // namespace vnect
