# Each subcommand lives in its own cmd_<name>.cc and registers itself (command_registry.h).
file(GLOB VNECT_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cc)
add_executable(vnect main.cc ${VNECT_COMMAND_SOURCES})
get_property(vnect_modules GLOBAL PROPERTY VNECT_MODULES)
target_link_libraries(vnect PRIVATE ${vnect_modules} CLI11::CLI11)
target_include_directories(vnect PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(vnect PRIVATE -Wall -Wextra)
