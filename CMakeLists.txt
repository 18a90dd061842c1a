cmake_minimum_required(VERSION 3.25)
project(vnect VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VNECT_BUILD_TESTS "Build unit and integration tests" ON)
option(VNECT_BUILD_BENCHMARKS "Build Google Benchmark targets" ON)
option(VNECT_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)

# Where the shared, read-only test data lives (../shared/data next to the checkout).
set(VNECT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Shared test data")
# Where scripts/fetch_models.sh puts the BlazePose models.
set(VNECT_MODEL_DIR "${CMAKE_SOURCE_DIR}/models" CACHE PATH "Model directory")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(VnectDependencies)
include(VnectTargets)

if(VNECT_BUILD_TESTS)
  enable_testing()
endif()
if(VNECT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VNECT_BUILD_FUZZERS needs clang: -DCMAKE_CXX_COMPILER=clang++ "
                        "-DCMAKE_C_COMPILER=clang (docs/fuzzing.md)")
  endif()
  # A fuzz build instruments every library, not just the fuzz targets: libFuzzer's coverage
  # guides the inputs through whatever a reader calls, and ASan/UBSan stop at the first fault
  # wherever it is. UBSan does not recover, so undefined behaviour is a crash the fuzzer keeps.
  add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  enable_testing()
  add_custom_target(fuzzers)
endif()

# One CMake target per folder; the order is the layering (a folder may only use those before it).
foreach(module core geometry skeleton filter grounding infer tracking regressor fitting io stream eval
               video output pipeline)
  if(EXISTS "${CMAKE_SOURCE_DIR}/src/vnect/${module}/CMakeLists.txt")
    add_subdirectory(src/vnect/${module})
  endif()
endforeach()

add_subdirectory(apps/vnect)
if(VNECT_BUILD_BENCHMARKS AND EXISTS "${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
if(VNECT_BUILD_TESTS AND EXISTS "${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt")
  add_subdirectory(tests)
endif()
