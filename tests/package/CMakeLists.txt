# The package test: install this build tree to a scratch prefix, build the
# outside project consumer/ against it with find_package(auvdive), run it,
# and compare its output byte for byte with the same main.cc built in this
# tree (package_consumer_reference). The consumer uses the paper's model
# from the testbed, so the test needs AUVDIVE_BUILD_TESTBED.
if(NOT AUVDIVE_BUILD_TESTBED)
  return()
endif()

add_executable(package_consumer_reference consumer/main.cc)
target_link_libraries(package_consumer_reference PRIVATE auvdive::controllers auvdive::testbed)
# The install copies the program too: building this target builds all of it.
add_dependencies(package_consumer_reference auvdive)

# The consumer is compiled like this tree (same compiler, build type and,
# under AUVDIVE_SANITIZE, the sanitizers the installed archives need).
set(consumer_flags "")
if(AUVDIVE_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME Package.InstalledConsumer COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
  -DREFERENCE=$<TARGET_FILE:package_consumer_reference>
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
  -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
  -DCONSUMER_FLAGS=${consumer_flags}
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_package.cmake)
set_tests_properties(Package.InstalledConsumer PROPERTIES TIMEOUT 600)
