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

if(VNECT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VNECT_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # The engine's sources compiled with libFuzzer and AddressSanitizer instrumentation.
  add_executable(tflite_reader_fuzzer tflite_reader_fuzzer.cc flatbuffer_reader.cc graph.cc
                                      tflite_reader.cc reference_ops.cc reference_executor.cc
                                      xnnpack_executor.cc)
  target_link_libraries(tflite_reader_fuzzer PRIVATE vnect_core vnect_xnnpack)
  target_compile_options(tflite_reader_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address)
  target_link_options(tflite_reader_fuzzer PRIVATE -fsanitize=fuzzer,address)
  add_executable(tflite_fuzz_seed tflite_fuzz_seed.cc)
  target_link_libraries(tflite_fuzz_seed PRIVATE vnect_infer_testing)
endif()
