#include "vnect/pipeline/regressor_factory.h"

#include <cstdlib>

#include "vnect/regressor/blazepose/blazepose_regressor.h"
#include "vnect/regressor/hands/hands_regressor.h"
#include "vnect/regressor/location_map/location_map_regressor.h"

namespace vnect {
namespace {

constexpr char kLocationMapPrefix[] = "vnect:";

}  // namespace

StatusOr<RegressorSpec> ParseRegressorSpec(const std::string& spec) {
  RegressorSpec parsed;
  if (spec.rfind(kLocationMapPrefix, 0) == 0) {
    parsed.kind = RegressorSpec::Kind::kLocationMap;
    parsed.description_path = spec.substr(sizeof(kLocationMapPrefix) - 1);
    if (parsed.description_path.empty()) {
      return InvalidArgumentError("--model vnect: needs a model description, e.g. vnect:model.json");
    }
    return parsed;
  }
  if (!blazepose::LandmarkModelFromName(spec)) {
    return InvalidArgumentError("--model '" + spec +
                                "' is not a model: use lite, full or heavy (BlazePose GHUM), or "
                                "vnect:DESC.json (a location-map network)");
  }
  parsed.blazepose_model = spec;
  return parsed;
}

Status RegressorFactoryOptions::Validate() const {
  if (num_threads < 1 || num_threads > 64) return InvalidArgumentError("--threads must be in [1, 64]");
  if (max_people < 1 || max_people > 64) return InvalidArgumentError("--max-people must be in [1, 64]");
  if (person_workers < 1 || person_workers > 64) {
    return InvalidArgumentError("person_workers must be in [1, 64]");
  }
  return OkStatus();
}

Status CheckMaxPeople(const RegressorSpec& spec, int max_people) {
  if (spec.kind == RegressorSpec::Kind::kLocationMap && max_people != 1) {
    return InvalidArgumentError("--max-people " + std::to_string(max_people) +
                                ": the location-map network (vnect:" + spec.description_path +
                                ") follows one person, as the paper's network does; use "
                                "--max-people 1 or a BlazePose model (lite, full, heavy)");
  }
  return OkStatus();
}

std::string DefaultModelDir() {
  const char* env = std::getenv("VNECT_MODEL_DIR");
  if (env != nullptr && *env != '\0') return env;
  return VNECT_DEFAULT_MODEL_DIR;
}

StatusOr<std::unique_ptr<PoseRegressor>> CreatePoseRegressor(const std::string& spec,
                                                             const RegressorFactoryOptions& options) {
  VNECT_RETURN_IF_ERROR(options.Validate());
  VNECT_ASSIGN_OR_RETURN(RegressorSpec parsed, ParseRegressorSpec(spec));
  VNECT_RETURN_IF_ERROR(CheckMaxPeople(parsed, options.max_people));
  if (parsed.kind == RegressorSpec::Kind::kLocationMap) {
    if (options.hands) {
      return InvalidArgumentError("--hands needs a BlazePose model (lite, full or heavy): the hand "
                                  "regions come from BlazePose's wrist, pinky and index landmarks");
    }
    return location_map::CreateLocationMapRegressor(parsed.description_path);
  }
  blazepose::BlazePoseOptions blazepose_options;
  blazepose_options.model = *blazepose::LandmarkModelFromName(parsed.blazepose_model);
  blazepose_options.model_dir = options.model_dir.empty() ? DefaultModelDir() : options.model_dir;
  blazepose_options.num_threads = options.num_threads;
  blazepose_options.people.max_people = options.max_people;
  blazepose_options.landmark_workers = options.person_workers;
  VNECT_ASSIGN_OR_RETURN(auto regressor, blazepose::BlazePoseRegressor::Create(blazepose_options));
  if (!options.hands) return std::unique_ptr<PoseRegressor>(std::move(regressor));
  hands::HandModelOptions hand_models;
  hand_models.model_dir = blazepose_options.model_dir;
  hand_models.landmark_model = options.hand_model;
  hand_models.num_threads = options.num_threads;
  hands::HandTrackerOptions hand_options;
  hand_options.workers = options.person_workers;
  VNECT_ASSIGN_OR_RETURN(auto tracker, hands::HandTracker::Create(hand_models, hand_options));
  return std::unique_ptr<PoseRegressor>(
      std::make_unique<hands::HandsRegressor>(std::move(regressor), std::move(tracker)));
}

}  // namespace vnect
