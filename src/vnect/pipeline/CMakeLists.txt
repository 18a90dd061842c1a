# The per-frame pipeline: source → regressor → back end → sinks; the only module with threads.
vnect_module(pipeline
  SOURCES latency_stats.cc pipeline.cc regressor_factory.cc run_job.cc run_outputs.cc
  PUBLIC_DEPS vnect_core vnect_video vnect_regressor vnect_io vnect_fitting vnect_geometry
              vnect_blazepose vnect_location_map Threads::Threads
  PRIVATE_DEPS opencv_highgui)
target_compile_definitions(vnect_pipeline PRIVATE VNECT_DEFAULT_MODEL_DIR="${VNECT_MODEL_DIR}")

vnect_test(pipeline_test
  SOURCES bounded_queue_test.cc pipeline_test.cc run_outputs_test.cc
  DEPS vnect_pipeline)

# The whole job on the shared video with the real models (tracking, outputs, jitter).
vnect_test(run_job_test
  SOURCES run_job_test.cc
  DEPS vnect_pipeline)

# `vnect run` as a user runs it: bad inputs fail before work; a short run writes every output.
vnect_test(run_command_test
  SOURCES run_command_test.cc
  DEPS opencv_videoio)
if(TARGET run_command_test)
  add_dependencies(run_command_test vnect)
endif()
