# One library, one folder per module. Sources are globbed per module (recursively: module
# sub-folders such as aerial/multirotor/ are picked up) so that adding a concept (header +
# source + test) needs no CMake edit.
file(GLOB_RECURSE RODYN_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/internal/*.cpp)
list(FILTER RODYN_SOURCES EXCLUDE REGEX "/(cli|io)/")

# The core: Eigen (public) and urdfdom (private) only.
add_library(rodyn STATIC ${RODYN_SOURCES})
add_library(rodyn::rodyn ALIAS rodyn)
target_include_directories(rodyn PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(rodyn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Threads: the batch module's thread pool (batch/thread_pool.hpp)
find_package(Threads REQUIRED)
target_link_libraries(rodyn PUBLIC Eigen3::Eigen Threads::Threads PRIVATE urdfdom::urdfdom_model)
rodyn_warnings(rodyn)

# rodyn::io: the files (scenario YAML for robots and aircraft, aircraft and propeller files,
# the controller registry that scenarios name); yaml-cpp stays private to it.
find_package(yaml-cpp REQUIRED)
file(GLOB RODYN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/internal/*.cpp)
add_library(rodyn_io STATIC ${RODYN_IO_SOURCES})
add_library(rodyn::io ALIAS rodyn_io)
set_target_properties(rodyn_io PROPERTIES EXPORT_NAME io)
target_include_directories(rodyn_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann_json (header-only) writes summary.json; BUILD_INTERFACE keeps it out of the export
target_link_libraries(rodyn_io PUBLIC rodyn PRIVATE yaml-cpp $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
rodyn_warnings(rodyn_io)

# The command-line front end lives in its own library so that tests can drive it.
file(GLOB RODYN_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(rodyn_cli STATIC ${RODYN_CLI_SOURCES})
target_include_directories(rodyn_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rodyn_cli PUBLIC rodyn rodyn_io PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
# `rodyn demo` finds its default scenarios (examples/sim) and the shared models from here.
target_compile_definitions(rodyn_cli PRIVATE RODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
rodyn_warnings(rodyn_cli)
