# Cross-module tests: the back end on real mocap, against the raw per-frame baseline.
vnect_test(backend_accuracy_test
  SOURCES backend_accuracy_test.cc
  DEPS vnect_fitting vnect_eval vnect_io)

if(NOT VNECT_BUILD_TESTS)
  return()
endif()

# A test that runs one of the shell scripts here with ARGN; exit 77 means skipped (a consumer that
# is not installed; under CI the scripts fail instead, see script_test_lib.sh).
function(vnect_script_test name script timeout_s)
  add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT ${timeout_s})
endfunction()

# three.js's BVHLoader imports what `vnect fit --bvh` writes.
vnect_script_test(bvh_threejs_import bvh_threejs_test.sh 120
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR}/tools/js)
# three.js's BVHLoader imports the body with both hands, every finger joint where it was fitted.
vnect_script_test(bvh_threejs_hands_import bvh_threejs_hands_test.sh 120
  $<TARGET_FILE:hand_skeleton_bvh_test> ${CMAKE_SOURCE_DIR}/tools/js)
# three.js's GLTFLoader and @pixiv/three-vrm(-animation) play what `vnect fit --gltf --vrma` and
# `vnect avatar` write, each joint (fingers too) where it was fitted; bad paths fail before any work.
vnect_script_test(gltf_vrma_threejs gltf_vrma_threejs_test.sh 300
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR}/tools/js)
# Blender 3.4's glTF importer takes what `vnect fit --gltf` writes: an armature, the action, the
# joints where they were fitted (skipped where blender is missing, a failure under CI).
vnect_script_test(gltf_blender_import gltf_blender_test.sh 300
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
# `vnect fit` fits the fingers to MediaPipe Holistic's hand landmarks (clean, noisy, a hand
# missing, hands swapped); its BVH has them, and three.js imports them where vnect put them.
vnect_script_test(fingers_fit fingers_fit_test.sh 300
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
# Blender 3.4's BVH importer takes what `vnect fit --bvh` and `vnect run --bvh` write.
vnect_script_test(bvh_blender_import bvh_blender_test.sh 300
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
# In Blender, `vnect run`'s BVH of the shared video (feet locked) stands on the grid.
vnect_script_test(run_bvh_floor_blender run_bvh_floor_blender_test.sh 300
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
# The live viewer page in headless Chromium draws what `vnect run --websocket` serves.
vnect_script_test(viewer_chromium viewer_chromium_test.sh 180
  $<TARGET_FILE:vnect> ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})
# `vnect run --display` shows the overlay in a real window (under Xvfb).
vnect_script_test(display_xvfb display_xvfb_test.sh 180 $<TARGET_FILE:vnect> ${VNECT_DATA_DIR})
# liblo's `oscdump` receives what `vnect run --vmc` sends, frame for frame.
vnect_script_test(vmc_oscdump vmc_oscdump_test.sh 120 $<TARGET_FILE:vnect> ${VNECT_DATA_DIR})
# The live path: an HTTP MJPEG stream served by FFmpeg at the video's frame rate.
# Two people side by side (the shared video and its mirror): both tracked, one id each, keypoints
# as a single-person run on each half gives (issue 10); the web viewer draws both.
vnect_script_test(multi_person_halves multi_person_halves_test.sh 900 $<TARGET_FILE:vnect>
                  ${VNECT_DATA_DIR} ${CMAKE_SOURCE_DIR})

vnect_script_test(live_stream live_stream_test.sh 120 $<TARGET_FILE:vnect> ${VNECT_DATA_DIR})
# Partial views (issue 14): the shared video cut to its top 300 rows and the desk-style close-up,
# against the issue's thresholds (scripts/partial_view_metrics.py).
vnect_script_test(partial_views partial_views_test.sh 240 $<TARGET_FILE:vnect> ${VNECT_DATA_DIR}
                  ${CMAKE_SOURCE_DIR})

# Faults mid-run (docs/run.md, "When things go wrong"). Their scratch files go to the build folder.
function(vnect_fault_test name script timeout_s)
  vnect_script_test(${name} ${script} ${timeout_s} $<TARGET_FILE:vnect> ${VNECT_DATA_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
endfunction()
# A video truncated or corrupt half-way: the frames before it, every output finished, exit 1.
vnect_fault_test(run_damaged_video run_damaged_video_test.sh 300)
# SIGINT and SIGTERM to a running `vnect run`: the outputs finished for the frames done, exit 0.
vnect_fault_test(run_signals run_signals_test.sh 300)
# An HTTP stream that drops, stalls, or comes back (--reconnect).
vnect_fault_test(run_stream_faults run_stream_faults_test.sh 300)
# A file size limit standing in for a full disk: exit 1, no half-file under the final name.
vnect_fault_test(run_disk_full run_disk_full_test.sh 300)
