find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers: model paths, seeded random states, finite differences, no-allocation guard.
file(GLOB RODYN_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(rodyn_test_support STATIC ${RODYN_TEST_SUPPORT})
target_include_directories(rodyn_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rodyn_test_support PUBLIC rodyn rodyn_io GTest::gtest nlohmann_json::nlohmann_json)
target_compile_definitions(rodyn_test_support PUBLIC
  RODYN_SHARED_MODELS_DIR="${RODYN_SHARED_MODELS_DIR}"
  RODYN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RODYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# One test executable per module: tests/<module>/**/*_test.cpp (sub-folders included, e.g.
# tests/aerial/multirotor/) -> test_<module>, CTest label <module>.
function(rodyn_module_tests module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${module} ${sources})
  target_link_libraries(test_${module} PRIVATE rodyn_test_support ${ARGN} GTest::gtest_main)
  rodyn_warnings(test_${module})
  gtest_discover_tests(test_${module} TEST_PREFIX "${module}." DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS "${module}")
endfunction()

rodyn_module_tests(core)
rodyn_module_tests(math)
rodyn_module_tests(spatial)
rodyn_module_tests(model)
rodyn_module_tests(kinematics)
rodyn_module_tests(dynamics)
rodyn_module_tests(qp)
rodyn_module_tests(ik)
rodyn_module_tests(sim)
rodyn_module_tests(cli rodyn_cli)
rodyn_module_tests(control)
rodyn_module_tests(contact)
rodyn_module_tests(wbc)
rodyn_module_tests(batch)
rodyn_module_tests(aerial)
rodyn_module_tests(io)

if(RODYN_WITH_PEERS_ENABLED)  # RodynOptional.cmake: peers found
  add_subdirectory(peers)
endif()

# Layering rule (STYLE.md §1): no header or source includes a module below it in DESIGN.md's order.
add_test(NAME layering.NoUpwardIncludes
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
