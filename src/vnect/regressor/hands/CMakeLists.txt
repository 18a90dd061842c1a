# MediaPipe Holistic's hand path (hand_recrop, hand_landmark_full) on vnect_infer, on top of a body
# regressor (`--hands`).
vnect_module(hands
  SOURCES hand_regions.cc hand_landmarker.cc hand_tracker.cc hands_regressor.cc
  PUBLIC_DEPS vnect_regressor vnect_blazepose vnect_infer opencv_core)

# The hand path against MediaPipe Holistic's own outputs on the shared photos and video; models
# missing or corrupt. The pipeline's WorkerPool runs the hands side by side.
vnect_test(hands_reference_test
  SOURCES hands_reference_test.cc ../blazepose/mediapipe_reference.cc
  DEPS vnect_hands vnect_pipeline nlohmann_json::nlohmann_json opencv_imgcodecs)

vnect_benchmark(hands_benchmark
  SOURCES hands_benchmark.cc
  DEPS vnect_hands vnect_pipeline opencv_imgcodecs)

# `vnect detect --hands` and `vnect run --hands` as a user runs them.
vnect_test(hands_command_test
  SOURCES hands_command_test.cc ../blazepose/mediapipe_reference.cc
  DEPS vnect_hands nlohmann_json::nlohmann_json opencv_imgcodecs)
if(TARGET hands_command_test)
  add_dependencies(hands_command_test vnect)
endif()
