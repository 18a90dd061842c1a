#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "vnect/regressor/hands/hand_landmarker.h"

namespace vnect::app {

// `--hand-model full|lite` of `vnect run` and `vnect detect`, read into `name` (default full);
// it needs the `--hands` flag. hands::HandLandmarkModelFromName turns the name into the network.
inline CLI::Option* AddHandModelOption(CLI::App& app, CLI::Option* hands_flag, std::string* name) {
  using hands::HandLandmarkModel;
  *name = hands::HandLandmarkModelName(HandLandmarkModel::kFull);
  return app
      .add_option("--hand-model", *name,
                  "hand landmark network: full (MediaPipe Holistic's) or lite (MediaPipe Hands' "
                  "lighter one: about half the cost, landmarks a little less exact)")
      ->check(CLI::IsMember({hands::HandLandmarkModelName(HandLandmarkModel::kLite),
                             hands::HandLandmarkModelName(HandLandmarkModel::kFull)}))
      ->needs(hands_flag)
      ->capture_default_str();
}

}  // namespace vnect::app
