cmake_minimum_required(VERSION 3.22)
project(rodyn VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Robot kinematics, dynamics, control and simulation")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)  # Findkdl_parser, Findmujoco
include(cmake/RodynOptional.cmake)

option(RODYN_BUILD_TESTS "Build the GoogleTest suites" ON)
rodyn_auto_option(RODYN_BUILD_BENCHMARKS "Build the Google Benchmark suites (bench/)")
option(RODYN_BUILD_EXAMPLES "Build the examples" ON)
rodyn_auto_option(RODYN_WITH_PEERS
  "Cross-check (tests/peers) and benchmark (bench/peers) against Orocos KDL with kdl_parser and MuJoCo")
option(RODYN_NATIVE "Compile with -march=native (benchmarking only; see docs/benchmarks.md)" OFF)
set(RODYN_SHARED_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models" CACHE PATH
  "Folder of the shared robot models (URDFs) that tests, benchmarks and examples load \
(compiled in as the macro RODYN_SHARED_MODELS_DIR); the tests also read its siblings ../refs \
(Pinocchio reference values) and ../packages (package:// meshes)")

include(GNUInstallDirs)
include(cmake/RodynWarnings.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Optional: Google Benchmark and the peers (orocos_kdl, kdl_parser, mujoco); absent -> skipped.
rodyn_resolve_auto_option(RODYN_BUILD_BENCHMARKS "Google Benchmark suites (bench/)" benchmark)
rodyn_resolve_auto_option(RODYN_WITH_PEERS "peer cross-checks and benchmarks (tests/peers, bench/peers)"
                          orocos_kdl kdl_parser mujoco)
if(NOT EXISTS "${RODYN_SHARED_MODELS_DIR}")
  message(WARNING "RODYN_SHARED_MODELS_DIR=${RODYN_SHARED_MODELS_DIR} does not exist: the tests, "
                  "benchmarks and examples that load the shared robot models will fail")
endif()

# Debian's KDL/MuJoCo are built for generic x86-64 with Eigen's default (16-byte) alignment.
# With RODYN_NATIVE every translation unit that shares Eigen types with them must agree on
# the alignment, so the whole project then uses 16-byte Eigen alignment (PEERS.md).
if(RODYN_NATIVE)
  # GCC 12 reports false -Wmaybe-uninitialized inside Eigen's AVX-512 packet code (inlined
  # into rodyn's translation units, so the SYSTEM include does not silence it).
  add_compile_options(-march=native -Wno-maybe-uninitialized)
  add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16 EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

add_subdirectory(src)
add_subdirectory(apps/rodyn)

# The Python module (python/): AUTO builds it when pybind11 (pybind11-dev) and NumPy for
# Debian's /usr/bin/python3 (python3-numpy, python3-dev) are installed.
rodyn_auto_option(RODYN_PYTHON "the Python module (python/, pybind11 + NumPy, /usr/bin/python3)")
string(TOUPPER "${RODYN_PYTHON}" _rodyn_py)
set(RODYN_PYTHON_ENABLED OFF)
set(RODYN_PYTHON_EXECUTABLE "/usr/bin/python3" CACHE FILEPATH
    "The Python interpreter the module is built for (Debian's own, with its NumPy and pytest)")
if(NOT _rodyn_py MATCHES "^(0|OFF|NO|FALSE)$")
  # pybind11 finds the interpreter through CMake's FindPython, pointed at Debian's
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE "${RODYN_PYTHON_EXECUTABLE}")
  find_package(pybind11 CONFIG QUIET)
  execute_process(COMMAND ${RODYN_PYTHON_EXECUTABLE} -c
    "import numpy, os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_config_var('INCLUDEPY'), 'Python.h'))"
    RESULT_VARIABLE _rodyn_np OUTPUT_QUIET ERROR_QUIET)
  if(pybind11_FOUND AND _rodyn_np EQUAL 0)
    set(RODYN_PYTHON_ENABLED ON)
    message(STATUS "rodyn: Python module: on (${RODYN_PYTHON_EXECUTABLE})")
  elseif(_rodyn_py MATCHES "^(1|ON|YES|TRUE)$")
    message(FATAL_ERROR "RODYN_PYTHON=ON: needs pybind11-dev, python3-numpy and python3-dev")
  else()
    message(STATUS "rodyn: Python module: skipped (install pybind11-dev python3-numpy python3-dev)")
  endif()
endif()


if(RODYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RODYN_BUILD_BENCHMARKS_ENABLED)
  add_subdirectory(bench)
endif()
if(RODYN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# ---- install and package -------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(DIRECTORY include/rodyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS rodyn rodyn_io EXPORT rodynTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rodynTargets NAMESPACE rodyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodyn)
configure_package_config_file(cmake/rodynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/rodynConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rodynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rodynConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/rodynConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rodyn)
# pkg-config: rodyn (the core) and rodyn-io (the file formats, with yaml-cpp); relocatable
# (paths relative to the .pc file), so `cmake --install --prefix DIR` works as well
file(RELATIVE_PATH RODYN_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(cmake/rodyn.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rodyn.pc @ONLY)
configure_file(cmake/rodyn-io.pc.in ${CMAKE_CURRENT_BINARY_DIR}/rodyn-io.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rodyn.pc ${CMAKE_CURRENT_BINARY_DIR}/rodyn-io.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# after enable_testing(): the module's pytest run is a ctest test
if(RODYN_PYTHON_ENABLED)
  add_subdirectory(python)
endif()
