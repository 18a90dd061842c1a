vnect_module(geometry
  SOURCES camera.cc camera_floor.cc rotation.cc floor_frame.cc frame_transform.cc output_frames.cc
  PUBLIC_DEPS vnect_core Eigen3::Eigen glog::glog
  PRIVATE_DEPS opencv_core opencv_calib3d)

vnect_test(geometry_test
  SOURCES camera_test.cc camera_floor_test.cc rotation_test.cc floor_frame_test.cc
          frame_transform_test.cc output_frames_test.cc
  DEPS vnect_geometry opencv_core)

vnect_fuzzer(camera_yaml_fuzzer
  SOURCES camera_yaml_fuzzer.cc
  DEPS vnect_geometry
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds/camera_yaml)
