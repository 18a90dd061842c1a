# Cross-module tests: the back end on real mocap, against the raw per-frame baseline.
vnect_test(backend_accuracy_test
  SOURCES backend_accuracy_test.cc
  DEPS vnect_fitting vnect_eval vnect_io)

# three.js's BVHLoader imports what `vnect fit --bvh` writes (skipped without tools/js/node_modules).
if(VNECT_BUILD_TESTS)
  add_test(NAME bvh_threejs_import
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bvh_threejs_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR}/tools/js)
  set_tests_properties(bvh_threejs_import PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# Blender 3.4's BVH importer takes what `vnect fit --bvh` and `vnect run --bvh` write (skipped
# where blender is not installed: it is not part of scripts/setup.sh, being large).
if(VNECT_BUILD_TESTS)
  add_test(NAME bvh_blender_import
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bvh_blender_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(bvh_blender_import PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# The live viewer page in headless Chromium draws what `vnect run --websocket` serves.
if(VNECT_BUILD_TESTS)
  add_test(NAME viewer_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer_chromium_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(viewer_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()

# `vnect run --display` shows the overlay in a real window (under Xvfb).
if(VNECT_BUILD_TESTS)
  add_test(NAME display_xvfb
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/display_xvfb_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR})
  set_tests_properties(display_xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
endif()

# liblo's `oscdump` receives what `vnect run --vmc` sends, frame for frame.
if(VNECT_BUILD_TESTS)
  add_test(NAME vmc_oscdump
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vmc_oscdump_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR})
  set_tests_properties(vmc_oscdump PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The live path: an HTTP MJPEG stream served by FFmpeg at the video's frame rate.
if(VNECT_BUILD_TESTS)
  add_test(NAME live_stream
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_stream_test.sh $<TARGET_FILE:vnect>
                   ${VNECT_DATA_DIR})
  set_tests_properties(live_stream PROPERTIES TIMEOUT 120)
endif()
