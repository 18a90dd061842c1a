vnect_module(grounding
  SOURCES ground_plane_estimator.cc foot_contact_detector.cc
  PUBLIC_DEPS vnect_core Eigen3::Eigen glog::glog)

vnect_test(grounding_test
  SOURCES ground_plane_estimator_test.cc foot_contact_detector_test.cc
  DEPS vnect_grounding)
