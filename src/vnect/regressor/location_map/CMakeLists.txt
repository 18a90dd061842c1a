# VNect location-map networks (paper §4.1): Caffe and ONNX through OpenCV's dnn, TFLite through
# the project's engine (vnect_infer).
vnect_module(location_map
  SOURCES model_description.cc location_map_network.cc opencv_network.cc heatmap_readout.cc
          location_map_regressor.cc tflite_network.cc
  PUBLIC_DEPS vnect_regressor vnect_tracking vnect_infer opencv_core opencv_imgproc opencv_dnn
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

vnect_fuzzer(model_description_fuzzer
  SOURCES model_description_fuzzer.cc
  DEPS vnect_location_map
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds/model_description)

# Test and benchmark networks are generated at build time with Debian's python3-onnx (the
# interpreter in /usr/bin: a pyenv or venv python3 on PATH usually lacks the Debian packages).
find_program(VNECT_SYSTEM_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT VNECT_SYSTEM_PYTHON3)
  find_program(VNECT_SYSTEM_PYTHON3 python3)
endif()
set(location_map_have_onnx FALSE)
if(VNECT_SYSTEM_PYTHON3)
  execute_process(COMMAND ${VNECT_SYSTEM_PYTHON3} -c "import onnx, numpy"
                  RESULT_VARIABLE location_map_onnx_rc OUTPUT_QUIET ERROR_QUIET)
  if(location_map_onnx_rc EQUAL 0)
    set(location_map_have_onnx TRUE)
  endif()
endif()
if(NOT location_map_have_onnx)
  message(WARNING "location_map: python3 with onnx and numpy not found (apt install python3-onnx "
                  "python3-numpy): its network tests and benchmark are not built")
  return()
endif()

set(generator ${CMAKE_CURRENT_SOURCE_DIR}/testdata/make_test_networks.py)
set(fixture_dir ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
add_custom_command(
  OUTPUT ${fixture_dir}/planted_truth.json ${fixture_dir}/colour_codes.json
  COMMAND ${VNECT_SYSTEM_PYTHON3} ${generator} ${fixture_dir}
  DEPENDS ${generator}
  COMMENT "location_map: writing test networks (ONNX, Caffe)")
add_custom_target(location_map_fixtures
  DEPENDS ${fixture_dir}/planted_truth.json ${fixture_dir}/colour_codes.json)

vnect_test(location_map_test
  SOURCES model_description_test.cc heatmap_readout_test.cc location_map_network_test.cc
          location_map_regressor_test.cc moving_target_test.cc testing/blob_frames.cc testing/bvh_clip.cc
  DEPS vnect_location_map opencv_imgcodecs nlohmann_json::nlohmann_json)
if(TARGET location_map_test)
  target_sources(location_map_test PRIVATE tflite_network_test.cc)
  target_link_libraries(location_map_test PRIVATE vnect_infer_testing)
endif()
if(TARGET location_map_test)
  add_dependencies(location_map_test location_map_fixtures)
  target_compile_definitions(location_map_test PRIVATE LOCATION_MAP_FIXTURE_DIR="${fixture_dir}")
endif()

set(bench_dir ${CMAKE_CURRENT_BINARY_DIR}/bench_networks)
add_custom_command(
  OUTPUT ${bench_dir}/vnect_shape.json
  COMMAND ${VNECT_SYSTEM_PYTHON3} ${generator} ${bench_dir} --benchmark
  DEPENDS ${generator}
  COMMENT "location_map: writing the paper-shaped network with random weights")
add_custom_target(location_map_bench_networks DEPENDS ${bench_dir}/vnect_shape.json)
vnect_benchmark(location_map_benchmark
  SOURCES location_map_benchmark.cc
  DEPS vnect_location_map)
if(TARGET location_map_benchmark)
  add_dependencies(location_map_benchmark location_map_bench_networks)
  target_compile_definitions(location_map_benchmark PRIVATE
    LOCATION_MAP_BENCH_DIR="${bench_dir}")
endif()
