# The per-frame pipeline: source → regressor → back end → sinks; the only module with threads.
vnect_module(pipeline
  SOURCES cnn_tracker_options.cc frame_processor.cc latency_stats.cc pipeline.cc regressor_factory.cc
          run_job.cc worker_pool.cc
  PUBLIC_DEPS vnect_core vnect_video vnect_regressor vnect_output vnect_fitting vnect_geometry
              vnect_blazepose vnect_hands vnect_location_map Threads::Threads)
target_compile_definitions(vnect_pipeline PRIVATE VNECT_DEFAULT_MODEL_DIR="${VNECT_MODEL_DIR}")

vnect_test(pipeline_test
  SOURCES bounded_queue_test.cc frame_processor_test.cc pipeline_test.cc worker_pool_test.cc
  DEPS vnect_pipeline vnect_io)

# The whole job on the shared video with the real models (tracking, outputs, jitter).
vnect_test(run_job_test
  SOURCES run_job_test.cc
  DEPS vnect_pipeline)

# Partial views: the shared video cropped to its upper body, against the uncropped run.
vnect_test(partial_view_test
  SOURCES partial_view_test.cc
  DEPS vnect_pipeline opencv_videoio)

# `vnect run` as a user runs it: bad inputs fail before work; a short run writes every output.
vnect_test(run_command_test
  SOURCES run_command_test.cc
  DEPS vnect_core opencv_videoio)
if(TARGET run_command_test)
  add_dependencies(run_command_test vnect)
endif()

# three.js's BVHLoader imports what `vnect run --bvh` writes for the shared video (skipped
# without tools/js/node_modules).
if(VNECT_BUILD_TESTS)
  add_test(NAME run_bvh_threejs_import
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bvh_threejs_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR}/tools/js)
  set_tests_properties(run_bvh_threejs_import PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
