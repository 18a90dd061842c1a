#include "vnect/core/ground.h"

namespace vnect {

std::string_view GroundStateName(GroundState state) {
  switch (state) {
    case GroundState::kEstimating:
      return "estimating";
    case GroundState::kEstimated:
      return "estimated";
    case GroundState::kGiven:
      return "given";
  }
  return "estimating";
}

std::optional<GroundState> GroundStateFromName(std::string_view name) {
  for (GroundState state : {GroundState::kEstimating, GroundState::kEstimated, GroundState::kGiven}) {
    if (GroundStateName(state) == name) return state;
  }
  return std::nullopt;
}

}  // namespace vnect
