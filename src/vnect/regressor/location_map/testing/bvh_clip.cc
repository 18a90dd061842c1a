#include "vnect/regressor/location_map/testing/bvh_clip.h"

#include <fstream>

#include <Eigen/Geometry>
#include <glog/logging.h>

namespace vnect::location_map::testing {
namespace {

struct Node {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;
  int first_channel = 0;
};

}  // namespace

int BvhClip::Index(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return int(i);
  }
  LOG(FATAL) << "BVH clip has no joint '" << name << "'";
  return -1;
}

StatusOr<BvhClip> ReadBvhClip(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFoundError("cannot open '" + path + "'");
  std::vector<Node> nodes;
  std::vector<int> stack;
  int num_channels = 0, pending = -1;
  std::string token;
  while (in >> token && token != "MOTION") {
    if (token == "ROOT" || token == "JOINT" || token == "End") {
      Node n;
      in >> n.name;
      if (token == "End") n.name = nodes[stack.back()].name + "_end";
      n.parent = stack.empty() ? -1 : stack.back();
      nodes.push_back(n);
      pending = int(nodes.size()) - 1;
    } else if (token == "{") {
      stack.push_back(pending);
    } else if (token == "}") {
      stack.pop_back();
    } else if (token == "OFFSET") {
      Node& n = nodes[stack.back()];
      in >> n.offset.x() >> n.offset.y() >> n.offset.z();
    } else if (token == "CHANNELS") {
      Node& n = nodes[stack.back()];
      int count = 0;
      in >> count;
      n.first_channel = num_channels;
      n.channels.resize(count);
      for (std::string& c : n.channels) in >> c;
      num_channels += count;
    }
  }
  int frames = 0;
  BvhClip clip;
  in >> token >> frames >> token >> token >> clip.frame_time_s;  // "Frames: N Frame Time: t"
  if (!in || frames <= 0) return DataLossError(path + ": no MOTION header");
  for (const Node& n : nodes) clip.names.push_back(n.name);
  std::vector<double> values(num_channels);
  std::vector<Eigen::Isometry3d> world(nodes.size());
  for (int f = 0; f < frames; ++f) {
    for (double& v : values) in >> v;
    if (!in) return DataLossError(path + ": truncated at frame " + std::to_string(f));
    std::vector<Eigen::Vector3d> positions(nodes.size());
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Node& n = nodes[i];
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.translation() = n.offset;
      Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
      for (size_t c = 0; c < n.channels.size(); ++c) {
        const double v = values[n.first_channel + c];
        const std::string& name = n.channels[c];
        const double rad = v * M_PI / 180.0;
        if (name == "Xposition") local.translation().x() += v;
        if (name == "Yposition") local.translation().y() += v;
        if (name == "Zposition") local.translation().z() += v;
        if (name == "Xrotation") rotation = rotation * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX());
        if (name == "Yrotation") rotation = rotation * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitY());
        if (name == "Zrotation") rotation = rotation * Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ());
      }
      local.linear() = rotation;
      world[i] = n.parent < 0 ? local : world[n.parent] * local;
      positions[i] = world[i].translation();
    }
    clip.positions.push_back(std::move(positions));
  }
  return clip;
}

}  // namespace vnect::location_map::testing
