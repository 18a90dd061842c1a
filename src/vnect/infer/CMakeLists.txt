vnect_module(infer
  SOURCES flatbuffer_reader.cc graph.cc graph_pruning.cc tflite_reader.cc reference_ops.cc reference_executor.cc
          xnnpack_executor.cc interpreter.cc
  PUBLIC_DEPS vnect_core
  PRIVATE_DEPS vnect_xnnpack)

# Writes small TFLite files field by field (libflatbuffers' builder) for tests and the fuzzer seed.
add_library(vnect_infer_testing STATIC test_model_builder.cc)
target_include_directories(vnect_infer_testing PUBLIC ${CMAKE_SOURCE_DIR}/src)

vnect_test(infer_test
  SOURCES interpreter_test.cc executor_test.cc tflite_reader_test.cc graph_pruning_test.cc
  DEPS vnect_infer vnect_infer_testing)

vnect_benchmark(interpreter_benchmark
  SOURCES interpreter_benchmark.cc
  DEPS vnect_infer)

# The fuzzer's seed (a graph with every op) is written by tflite_fuzz_seed; see the fuzzer's header.
vnect_fuzzer(tflite_reader_fuzzer
  SOURCES tflite_reader_fuzzer.cc
  DEPS vnect_infer)
if(VNECT_BUILD_FUZZERS)
  add_executable(tflite_fuzz_seed tflite_fuzz_seed.cc)
  target_link_libraries(tflite_fuzz_seed PRIVATE vnect_infer_testing)
endif()
