vnect_module(eval
  SOURCES metrics.cc mocap_floor.cc stature.cc synthetic_observations.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_io
  PRIVATE_DEPS vnect_skeleton)

vnect_test(eval_test
  SOURCES metrics_test.cc mocap_floor_test.cc stature_test.cc synthetic_observations_test.cc
  DEPS vnect_eval vnect_skeleton)

# `vnect synth` and `vnect eval` as a user runs them.
vnect_test(synth_eval_command_test
  SOURCES synth_eval_command_test.cc
  DEPS vnect_core nlohmann_json::nlohmann_json)
if(TARGET synth_eval_command_test)
  add_dependencies(synth_eval_command_test vnect)
endif()
