# cmake -P script run by the test Package.InstalledConsumer (see
# CMakeLists.txt here): install, configure and build the consumer against
# the install, run it, compare with the in-tree build. Any step failing
# fails the test with that step's output.
foreach(var BUILD_DIR CONSUMER_DIR WORK_DIR REFERENCE CXX_COMPILER)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_package.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix ${WORK_DIR}/prefix)
set(consumer_build ${WORK_DIR}/consumer-build)
file(REMOVE_RECURSE ${WORK_DIR})  # nothing from an earlier run can help

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

step("cmake --install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configuring the consumer" ${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${consumer_build}
  -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}"
  "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
# The package came from the scratch prefix, not from somewhere else.
file(STRINGS ${consumer_build}/CMakeCache.txt auvdive_dir REGEX "^auvdive_DIR:")
if(NOT auvdive_dir STREQUAL "auvdive_DIR:PATH=${prefix}/lib/cmake/auvdive")
  message(FATAL_ERROR "the consumer found the package elsewhere: ${auvdive_dir}")
endif()
step("building the consumer" ${CMAKE_COMMAND} --build ${consumer_build})
step("running the consumer" ${consumer_build}/consumer)
set(installed "${step_output}")
step("running the in-tree reference" ${REFERENCE})
set(in_tree "${step_output}")
string(REGEX MATCHALL "\n" lines "${installed}")
list(LENGTH lines count)
if(NOT count EQUAL 10)
  message(FATAL_ERROR "the consumer printed ${count} lines, not 10:\n${installed}")
endif()
if(NOT installed STREQUAL in_tree)
  message(FATAL_ERROR "the installed package computes differently from the tree:\n"
    "installed:\n${installed}\nin tree:\n${in_tree}")
endif()
message(STATUS "consumer output (equal to the in-tree build):\n${installed}")
