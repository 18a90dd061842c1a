#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vnect/core/status.h"

namespace vnect::location_map::testing {

// World positions of every joint and End Site of a BVH clip, per frame, in the file's units and
// axes. A small reader for the moving-target test only (offsets, CHANNELS in any order, End Site
// named "<parent>_end"); the project's full reader lives in src/vnect/io.
struct BvhClip {
  double frame_time_s = 0;
  std::vector<std::string> names;                        // Joint and End Site names.
  std::vector<std::vector<Eigen::Vector3d>> positions;  // [frame][index in names].

  int Index(const std::string& name) const;  // CHECKs that the name exists.
};

StatusOr<BvhClip> ReadBvhClip(const std::string& path);

}  // namespace vnect::location_map::testing
