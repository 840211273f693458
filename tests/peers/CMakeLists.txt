# Cross-checks against Orocos KDL and MuJoCo (Debian packages). Built without -march=native
# flags of their own: see the alignment note in the top-level CMakeLists.txt.
find_package(orocos_kdl REQUIRED)
find_package(kdl_parser REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)

file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(sources)
  add_executable(test_peers ${sources})
  target_include_directories(test_peers SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${kdl_parser_INCLUDE_DIRS} ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(test_peers PRIVATE rodyn_test_support ${orocos_kdl_LIBRARIES} ${kdl_parser_LIBRARIES} ${MUJOCO_LIBRARY} GTest::gtest_main)
  gtest_discover_tests(test_peers TEST_PREFIX "peers." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "peers")
endif()
