# Live network outputs: VMC over OSC/UDP (liblo) and WebSocket (websocketpp on Boost.Asio).
find_library(LIBLO_LIBRARY lo REQUIRED)
find_path(LIBLO_INCLUDE_DIR lo/lo.h REQUIRED)

vnect_module(stream
  SOURCES vmc_sender.cc websocket_server.cc
  PUBLIC_DEPS vnect_core vnect_geometry vnect_skeleton
  PRIVATE_DEPS ${LIBLO_LIBRARY} Threads::Threads)
target_include_directories(vnect_stream SYSTEM PRIVATE ${LIBLO_INCLUDE_DIR})
# websocketpp 0.8.2 (Debian 12) declares constructors as template-ids, which C++20 rejects; the
# files that include it are compiled as C++17 (the later -std wins).
set_source_files_properties(websocket_server.cc websocket_server_test.cc
  PROPERTIES COMPILE_OPTIONS "-std=c++17")

vnect_test(stream_test
  SOURCES vmc_sender_test.cc websocket_server_test.cc
  DEPS vnect_stream vnect_skeleton vnect_io Threads::Threads)

vnect_fuzzer(websocket_request_fuzzer
  SOURCES websocket_request_fuzzer.cc
  DEPS Threads::Threads
  SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_seeds/websocket_request)
if(TARGET websocket_request_fuzzer)
  set_source_files_properties(websocket_request_fuzzer.cc PROPERTIES COMPILE_OPTIONS "-std=c++17")
endif()
