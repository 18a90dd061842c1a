vnect_module(infer
  SOURCES flatbuffer_reader.cc graph.cc tflite_reader.cc reference_ops.cc reference_executor.cc
          xnnpack_executor.cc interpreter.cc
  PUBLIC_DEPS vnect_core
  PRIVATE_DEPS vnect_xnnpack)

vnect_test(infer_test
  SOURCES interpreter_test.cc executor_test.cc tflite_reader_test.cc
  DEPS vnect_infer)
