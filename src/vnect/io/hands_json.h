#pragma once

#include <nlohmann/json.hpp>

#include "vnect/core/hands.h"
#include "vnect/core/status.h"
#include "vnect/io/jsonl.h"

// The "hands" field shared by detect JSON, pose lines and observation lines (issue 9):
//   "hands": {"left": {"landmarks": [[u, v, z] x21], "world_landmarks": [[x, y, z] x21],
//                      "tracked": bool, "score": s} | null,
//             "right": ... }
// Pixels for "landmarks" (z: the network's relative depth, on the scale of u), mm in camera axes
// for "world_landmarks". "left" is the person's left hand. null: the hand was not looked for.
namespace vnect::jsonl {

nlohmann::json HandsToJson(const Hands& hands);

// Reads the value of a "hands" field; `field` names it in error messages.
StatusOr<Hands> HandsFromJson(const nlohmann::json& value, const std::string& field,
                              const Location& where);

}  // namespace vnect::jsonl
