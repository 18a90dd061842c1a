#include "vnect/io/mannequin_mesh.h"

#include <cmath>
#include <string_view>

namespace vnect {
namespace {

// Capsule radius of the bone ending at a joint, by the joint's name, as a fraction of the height.
struct BoneRadius {
  std::string_view joint;
  double fraction_of_height;
};
constexpr BoneRadius kBoneRadii[] = {
    {"spine", 0.075},      {"neck", 0.08},        {"head", 0.028},      {"head_top", 0.048},
    {"r_shoulder", 0.032}, {"l_shoulder", 0.032}, {"r_elbow", 0.03},    {"l_elbow", 0.03},
    {"r_wrist", 0.024},    {"l_wrist", 0.024},    {"r_hand", 0.022},    {"l_hand", 0.022},
    {"r_hip", 0.055},      {"l_hip", 0.055},      {"r_knee", 0.045},    {"l_knee", 0.045},
    {"r_ankle", 0.034},    {"l_ankle", 0.034},    {"r_toe", 0.012},     {"l_toe", 0.012},
};
// Joints beyond the body's (the fingers).
constexpr double kOtherBoneRadius = 0.006;

// Around each capsule; rings per hemisphere.
constexpr int kSegments = 12;
constexpr int kHemisphereRings = 4;

double RadiusFraction(std::string_view joint) {
  for (const BoneRadius& bone : kBoneRadii) {
    if (bone.joint == joint) return bone.fraction_of_height;
  }
  return kOtherBoneRadius;
}

// A capsule from `a` to `b` of radius `r`, every vertex bound to `joint`.
void AddCapsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double r, uint16_t joint,
                SkinnedMesh* mesh) {
  const Eigen::Vector3d u = (b - a).norm() > 1e-9 ? Eigen::Vector3d((b - a).normalized())
                                                  : Eigen::Vector3d::UnitY();
  // v ⟂ u, and w = u × v so that (v, w, u) is right-handed and the triangles below face outwards.
  const Eigen::Vector3d v = u.unitOrthogonal();
  const Eigen::Vector3d w = u.cross(v);
  const uint32_t first = static_cast<uint32_t>(mesh->positions.size());
  const int rings = 2 * (kHemisphereRings + 1);
  for (int i = 0; i < rings; ++i) {
    // From the pole at a (−π/2) to the equator at a, then from the equator at b to its pole.
    const bool at_a = i <= kHemisphereRings;
    const double phi = at_a ? M_PI / 2 * (static_cast<double>(i) / kHemisphereRings - 1.0)
                            : M_PI / 2 * (i - kHemisphereRings - 1) / kHemisphereRings;
    const Eigen::Vector3d& centre = at_a ? a : b;
    for (int s = 0; s < kSegments; ++s) {
      const double t = 2 * M_PI * s / kSegments;
      const Eigen::Vector3d n =
          std::cos(phi) * (std::cos(t) * v + std::sin(t) * w) + std::sin(phi) * u;
      mesh->positions.push_back((centre + r * n).cast<float>());
      mesh->normals.push_back(n.cast<float>());
      mesh->joints.push_back(joint);
    }
  }
  for (int i = 0; i + 1 < rings; ++i) {
    for (int s = 0; s < kSegments; ++s) {
      const uint32_t a0 = first + i * kSegments + s;
      const uint32_t a1 = first + i * kSegments + (s + 1) % kSegments;
      const uint32_t b0 = a0 + kSegments;
      const uint32_t b1 = a1 + kSegments;
      mesh->indices.insert(mesh->indices.end(), {a0, a1, b1, a0, b1, b0});
    }
  }
}

}  // namespace

SkinnedMesh MannequinMesh(const Skeleton& skeleton, const GltfRestPose& rest) {
  const SkeletonTopology& topology = skeleton.topology();
  const double height_m = skeleton.HeightMm() * 1e-3;
  SkinnedMesh mesh;
  for (int j = 0; j < topology.num_joints(); ++j) {
    const int parent = topology.parent(j);
    if (parent < 0) continue;
    const double r = RadiusFraction(topology.name(j)) * height_m;
    Eigen::Vector3d a = rest.positions_m[parent];
    Eigen::Vector3d b = rest.positions_m[j];
    if (topology.children(j).empty()) {
      // A leaf (head top, hand, toe, finger tip) ends the body: its capsule stays inside the bone
      // (a sphere at its middle when shorter than the capsule's width), so the head ends at the
      // height and the toes at the floor.
      const Eigen::Vector3d middle = (a + b) / 2;
      const Eigen::Vector3d inset = (b - a).normalized() * r;
      const bool sphere = (b - a).norm() <= 2 * r;
      a = sphere ? middle : Eigen::Vector3d(a + inset);
      b = sphere ? middle : Eigen::Vector3d(b - inset);
    }
    AddCapsule(a, b, r, static_cast<uint16_t>(parent), &mesh);
  }
  return mesh;
}

}  // namespace vnect
