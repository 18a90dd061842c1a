vnect_module(tracking
  SOURCES box_tracker.cc
  PUBLIC_DEPS vnect_core)

vnect_test(tracking_test
  SOURCES box_tracker_test.cc
  DEPS vnect_tracking)
