#pragma once

#include <nlohmann/json.hpp>

#include "vnect/output/frame_result.h"

namespace vnect {

// The several-people pose line (docs/data_formats.md), one per frame:
//   {"frame", "timestamp_us", "people": [{"id": k, …the pose line's fields…}, …]}
// Each person's fields are what the single-person pose line writes for them (PoseToJson), less
// frame and timestamp_us, which the line has once; ascending ids; an empty list when nobody is in
// view.
nlohmann::json PeopleLineJson(const FrameResult& result);

}  // namespace vnect
