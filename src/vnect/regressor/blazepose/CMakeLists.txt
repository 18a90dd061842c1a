# BlazePose GHUM 3D: MediaPipe's pose pipeline (detector, region, landmark network) on vnect_infer.
vnect_module(blazepose
  SOURCES rect.cc ssd_anchors.cc pose_detection.cc image_to_tensor.cc region_of_interest.cc
          landmark_decoding.cc aux_landmark_smoother.cc joint_mapping.cc person_tracks.cc
          search_regions.cc
          person_mask.cc blazepose_regressor.cc
          blazepose_drawing.cc
  PUBLIC_DEPS vnect_regressor vnect_infer opencv_core opencv_imgproc)

# Pre- and post-processing against hand-computed values and MediaPipe's recorded regions.
vnect_test(blazepose_test
  SOURCES ssd_anchors_test.cc pose_detection_test.cc image_to_tensor_test.cc
          region_of_interest_test.cc landmark_decoding_test.cc aux_landmark_smoother_test.cc
          joint_mapping_test.cc person_tracks_test.cc search_regions_test.cc person_mask_test.cc
          mediapipe_reference.cc
  DEPS vnect_blazepose nlohmann_json::nlohmann_json opencv_imgcodecs)

# The whole regressor against MediaPipe's own outputs on the shared photos and video.
vnect_test(blazepose_reference_test
  SOURCES blazepose_regressor_test.cc mediapipe_reference.cc
  DEPS vnect_blazepose nlohmann_json::nlohmann_json opencv_imgcodecs opencv_videoio)

vnect_benchmark(blazepose_benchmark
  SOURCES blazepose_benchmark.cc
  DEPS vnect_blazepose opencv_videoio)

# `vnect detect` as a user runs it (JSON, nobody found, bad input).
vnect_test(detect_command_test
  SOURCES detect_command_test.cc mediapipe_reference.cc
  DEPS vnect_blazepose nlohmann_json::nlohmann_json opencv_imgcodecs)
if(TARGET detect_command_test)
  add_dependencies(detect_command_test vnect)
endif()
