# Cross-module tests: the back end on real mocap, against the raw per-frame baseline.
vnect_test(backend_accuracy_test
  SOURCES backend_accuracy_test.cc
  DEPS vnect_fitting vnect_eval vnect_io)
