# FrameResult and the sinks (FrameSink: JSON Lines, BVH, overlay video, window, VMC, WebSocket).
# Below pipeline/ in the layering: a sink can use only what the frame result carries.
vnect_module(output
  SOURCES bvh_sink.cc floor_summary.cc gltf_sink.cc jsonl_sink.cc overlay_sink.cc people_bvh_sink.cc
          people_line.cc run_outputs.cc single_person.cc sink_list.cc vmc_sink.cc websocket_sink.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_skeleton vnect_regressor vnect_io vnect_stream
              vnect_video
  PRIVATE_DEPS opencv_highgui)

vnect_test(output_test
  SOURCES floor_summary_test.cc gltf_sink_test.cc run_outputs_test.cc sink_list_test.cc
  DEPS vnect_output)
