# The Python module `auvdive` (pybind11) into build/python, so that
#   PYTHONPATH=build/python /usr/bin/python3 -c 'import auvdive'
# works. The interpreter is Debian's (its numpy and pytest are Debian
# packages); another python3 may come first on PATH, so it is named here.
set(AUVDIVE_PYTHON /usr/bin/python3 CACHE FILEPATH
  "The Python interpreter the module is built for and its tests run with")
set(Python3_EXECUTABLE ${AUVDIVE_PYTHON})
set(PYTHON_EXECUTABLE ${AUVDIVE_PYTHON})
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(auvdive_python MODULE
  ${CMAKE_CURRENT_SOURCE_DIR}/module.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/env.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/run_api.cc)
set_target_properties(auvdive_python PROPERTIES
  OUTPUT_NAME auvdive
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(auvdive_python PRIVATE auvdive_sim auvdive_controllers)

# tests/python: one ctest entry running the pytest suite with the module
# and the auvdive program of this build
if(AUVDIVE_BUILD_TESTS)
  add_test(NAME Python.pytest
    COMMAND ${AUVDIVE_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(Python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;AUVDIVE_BINARY=${CMAKE_BINARY_DIR}/auvdive;AUVDIVE_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
    TIMEOUT 600)
  add_dependencies(auvdive_python auvdive)  # the tests compare with `auvdive run`
endif()
