# Every third-party dependency is a Debian 12 package; scripts/setup.sh installs them all.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui dnn calib3d)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)  # glTF, VRM and VRM Animation files (io/gltf_model.h)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

# Debian's XNNPACK ships neither pkg-config nor a CMake config.
find_path(XNNPACK_INCLUDE_DIR xnnpack.h REQUIRED)
find_library(XNNPACK_LIBRARY XNNPACK REQUIRED)
find_library(PTHREADPOOL_LIBRARY pthreadpool REQUIRED)
add_library(vnect_xnnpack INTERFACE)
target_include_directories(vnect_xnnpack SYSTEM INTERFACE ${XNNPACK_INCLUDE_DIR})
target_link_libraries(vnect_xnnpack INTERFACE ${XNNPACK_LIBRARY} ${PTHREADPOOL_LIBRARY} Threads::Threads)

if(VNECT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VNECT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
