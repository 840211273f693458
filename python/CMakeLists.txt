# The Python module `rodyn` (pybind11 + NumPy), built against Debian's own interpreter
# (/usr/bin/python3, where Debian's NumPy and pytest live; another python3 may come first on
# PATH): RODYN_PYTHON_EXECUTABLE overrides it. The package folder build/python/rodyn holds the
# extension (_rodyn) and the pure-Python part; PYTHONPATH=build/python imports it.
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

file(GLOB RODYN_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(_rodyn ${RODYN_PY_SOURCES})
target_link_libraries(_rodyn PRIVATE rodyn rodyn_io)
target_include_directories(_rodyn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(RODYN_PY_PACKAGE ${PROJECT_BINARY_DIR}/python/rodyn)
set_target_properties(_rodyn PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RODYN_PY_PACKAGE})
file(GLOB RODYN_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rodyn/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/rodyn/*.pyi)
foreach(f ${RODYN_PY_FILES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${RODYN_PY_PACKAGE}/${name} COPYONLY)
endforeach()

# cmake --install: into <prefix>/lib/python3.X/dist-packages/rodyn, where Debian's python3
# looks for a /usr/local prefix (another prefix: add that folder to PYTHONPATH)
set(RODYN_PY_SITE "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages")
install(TARGETS _rodyn LIBRARY DESTINATION ${RODYN_PY_SITE}/rodyn)
install(FILES ${RODYN_PY_FILES} DESTINATION ${RODYN_PY_SITE}/rodyn)

if(RODYN_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -W ignore::DeprecationWarning
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RODYN_SHARED_MODELS_DIR=${RODYN_SHARED_MODELS_DIR}"
    LABELS python)
  # views and results used after their Model and Data are gone, under valgrind (any invalid
  # read, NumPy's included, fails the test)
  find_program(RODYN_VALGRIND valgrind)
  if(RODYN_VALGRIND)
    add_test(NAME python.lifetime_valgrind
             COMMAND ${RODYN_VALGRIND} --error-exitcode=3 --errors-for-leak-kinds=none -q
                     ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/lifetime_check.py)
    set_tests_properties(python.lifetime_valgrind PROPERTIES
      ENVIRONMENT "PYTHONMALLOC=malloc;PYTHONPATH=${PROJECT_BINARY_DIR}/python;RODYN_SHARED_MODELS_DIR=${RODYN_SHARED_MODELS_DIR}"
      LABELS python PASS_REGULAR_EXPRESSION "lifetime ok")
  endif()
endif()
