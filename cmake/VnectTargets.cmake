# vnect_module(NAME SOURCES a.cc b.cc PUBLIC_DEPS ... PRIVATE_DEPS ...)
# Defines library vnect_<NAME> for src/vnect/<NAME>/; headers are included as "vnect/<NAME>/x.h".
function(vnect_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(vnect_${name} STATIC ${ARG_SOURCES})
  target_include_directories(vnect_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(vnect_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  target_compile_options(vnect_${name} PRIVATE -Wall -Wextra)
  set_property(GLOBAL APPEND PROPERTY VNECT_MODULES vnect_${name})
endfunction()

# vnect_test(NAME SOURCES a_test.cc ... DEPS ...)
# One GoogleTest binary; tests see VNECT_DATA_DIR and VNECT_MODEL_DIR as compile definitions.
function(vnect_test name)
  if(NOT VNECT_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    VNECT_DATA_DIR="${VNECT_DATA_DIR}" VNECT_MODEL_DIR="${VNECT_MODEL_DIR}"
    VNECT_SOURCE_DIR="${CMAKE_SOURCE_DIR}" VNECT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  include(GoogleTest)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# vnect_benchmark(NAME SOURCES a_benchmark.cc ... DEPS ...)
function(vnect_benchmark name)
  if(NOT VNECT_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE
    VNECT_DATA_DIR="${VNECT_DATA_DIR}" VNECT_MODEL_DIR="${VNECT_MODEL_DIR}")
endfunction()

# vnect_fuzzer(NAME SOURCES a_fuzzer.cc DEPS ... [SEEDS dir])
# A libFuzzer target, built only with -DVNECT_BUILD_FUZZERS=ON (clang; docs/fuzzing.md) and part of
# the `fuzzers` target. With SEEDS, ctest runs it once over its seed corpus (in the repository), so
# a seed that crashes is caught without a fuzzing campaign.
function(vnect_fuzzer name)
  if(NOT VNECT_BUILD_FUZZERS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "SEEDS" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzzers ${name})
  if(ARG_SEEDS)
    add_test(NAME ${name}_seeds COMMAND ${name} -runs=0 ${ARG_SEEDS})
  endif()
endfunction()
