vnect_module(io
  SOURCES
    animation_file.cc
    atomic_output_file.cc
    bvh_reader.cc
    bvh_writer.cc
    gltf_model.cc
    gltf_rest_skeleton.cc
    gltf_writer.cc
    fitted_hands_json.cc
    hands_json.cc
    jsonl.cc
    mannequin_mesh.cc
    mocap_clip.cc
    observation_jsonl.cc
    pose_jsonl.cc
    skeletal_animation.cc
    vrm_animation_writer.cc
    vrm_avatar_writer.cc
    vrm_humanoid.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_skeleton nlohmann_json::nlohmann_json
              TinyGLTF::TinyGLTF)

vnect_test(io_test
  SOURCES
    atomic_output_file_test.cc
    bvh_reader_test.cc
    bvh_writer_test.cc
    gltf_rest_skeleton_test.cc
    gltf_writer_test.cc
    hands_json_test.cc
    mocap_clip_test.cc
    observation_jsonl_test.cc
    pose_jsonl_test.cc
  DEPS vnect_io)

foreach(reader observation_jsonl pose_jsonl bvh_reader)
  vnect_fuzzer(${reader}_fuzzer
    SOURCES ${reader}_fuzzer.cc
    DEPS vnect_io
    SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds/${reader})
endforeach()

# The body with both hands: fit and BVH (tests/bvh_threejs_hands_test.sh imports its BVH).
vnect_test(hand_skeleton_bvh_test
  SOURCES hand_skeleton_bvh_test.cc
  DEPS vnect_io vnect_fitting)
