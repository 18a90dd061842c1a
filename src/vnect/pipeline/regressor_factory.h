#pragma once

#include <memory>
#include <string>

#include "vnect/core/status.h"
#include "vnect/regressor/hands/hand_landmarker.h"
#include "vnect/regressor/pose_regressor.h"

namespace vnect {

// What `--model` names.
struct RegressorSpec {
  enum class Kind { kBlazePose, kLocationMap };
  Kind kind = Kind::kBlazePose;
  std::string blazepose_model = "full";  // kBlazePose: "lite", "full" or "heavy".
  std::string description_path;          // kLocationMap: the model description JSON.
};

// Parses "lite" | "full" | "heavy" (BlazePose GHUM landmark networks) or "vnect:DESC.json"
// (a location-map network described by DESC.json). Errors list the accepted forms.
StatusOr<RegressorSpec> ParseRegressorSpec(const std::string& spec);

struct RegressorFactoryOptions {
  // Folder with the BlazePose models (scripts/fetch_models.sh); empty = DefaultModelDir().
  std::string model_dir;
  // Inference threads per network, >= 1.
  int num_threads = 1;
  // MediaPipe Holistic's hand path on top of the body (--hands; BlazePose models only): every
  // person gets their hands (PersonEstimate::hands). Needs the two hand models in model_dir.
  bool hands = false;
  // The hand landmark network of that path (--hand-model): Holistic's full one, or lite.
  hands::HandLandmarkModel hand_model = hands::HandLandmarkModel::kFull;
  // People followed at once (BlazePose only: the location-map network is single-person), >= 1.
  int max_people = 1;
  // Copies of the per-person networks (and of the hand networks), one per worker that follows
  // people (with hands: hands) side by side, >= 1.
  int person_workers = 1;

  Status Validate() const;
};

// $VNECT_MODEL_DIR if set, else the models/ folder of the source tree this was built from.
std::string DefaultModelDir();

// Whether `spec` can follow `max_people` people: kInvalidArgument for a location-map network
// asked for more than one.
Status CheckMaxPeople(const RegressorSpec& spec, int max_people);

// Creates the regressor `spec` names, loading its networks (a missing model is kNotFound saying
// how to fetch it).
StatusOr<std::unique_ptr<PoseRegressor>> CreatePoseRegressor(const std::string& spec,
                                                             const RegressorFactoryOptions& options);

}  // namespace vnect
