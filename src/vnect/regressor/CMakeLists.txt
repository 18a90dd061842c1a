# The PoseRegressor interface; each network lives in its own sub-folder and target.
add_library(vnect_regressor INTERFACE)
target_include_directories(vnect_regressor INTERFACE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(vnect_regressor INTERFACE vnect_core opencv_core)
foreach(network blazepose location_map hands)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${network}/CMakeLists.txt")
    add_subdirectory(${network})
  endif()
endforeach()
