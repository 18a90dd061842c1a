vnect_module(eval
  SOURCES metrics.cc synthetic_observations.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_io)

vnect_test(eval_test
  SOURCES metrics_test.cc synthetic_observations_test.cc
  DEPS vnect_eval)
