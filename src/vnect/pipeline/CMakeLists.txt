# The per-frame pipeline: source → regressor → back end → sinks; the only module with threads.
vnect_module(pipeline
  SOURCES latency_stats.cc pipeline.cc run_outputs.cc
  PUBLIC_DEPS vnect_core vnect_video vnect_regressor vnect_io Threads::Threads
  PRIVATE_DEPS opencv_highgui)

vnect_test(pipeline_test
  SOURCES bounded_queue_test.cc pipeline_test.cc run_outputs_test.cc
  DEPS vnect_pipeline)
