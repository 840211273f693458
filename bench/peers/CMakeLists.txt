# Side-by-side benchmarks: rodyn, Orocos KDL and MuJoCo in one binary. The harnesses that build
# the peer models from the same URDF live in tests/peers. Added only when the peers were found
# (RODYN_WITH_PEERS, top-level CMakeLists.txt; cmake/Find{kdl_parser,mujoco}.cmake).
set(harness_dir ${PROJECT_SOURCE_DIR}/tests/peers)
if(NOT TARGET rodyn_peer_harness)
  add_library(rodyn_peer_harness STATIC ${harness_dir}/peer_urdf.cpp ${harness_dir}/kdl_harness.cpp ${harness_dir}/mujoco_harness.cpp)
  target_include_directories(rodyn_peer_harness PUBLIC ${harness_dir})
  target_include_directories(rodyn_peer_harness SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(rodyn_peer_harness PUBLIC rodyn ${orocos_kdl_LIBRARIES}
                        kdl_parser::kdl_parser mujoco::mujoco)
  rodyn_warnings(rodyn_peer_harness)
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(sources)
  add_executable(peers_bench ${sources})
  target_link_libraries(peers_bench PRIVATE rodyn_peer_harness benchmark::benchmark)
  target_include_directories(peers_bench PRIVATE ${PROJECT_SOURCE_DIR}/bench)
  target_compile_definitions(peers_bench PRIVATE RODYN_SHARED_MODELS_DIR="${RODYN_SHARED_MODELS_DIR}")
  set_target_properties(peers_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
