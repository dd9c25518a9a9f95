# Example controller plugins (controllers/controller_plugin.h), each a
# MODULE library (dlopen'ed, never linked): build/examples/plugins/lib*.so.
# auvdive_pd is the example of the README and scenarios/plugin_pd.yaml;
# the auvdive_test_* modules fail on purpose for tests/plugin.

function(auvdive_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/controllers)
  target_link_libraries(${name} PRIVATE m)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF C_VISIBILITY_PRESET default)
endfunction()

auvdive_plugin(auvdive_pd pd_depth.c)
auvdive_plugin(auvdive_test_failing test_failing.c)
auvdive_plugin(auvdive_test_wrong_abi test_failing.c)
target_compile_definitions(auvdive_test_wrong_abi PRIVATE AUVDIVE_TEST_ABI=2)
auvdive_plugin(auvdive_test_no_destroy test_failing.c)
target_compile_definitions(auvdive_test_no_destroy PRIVATE AUVDIVE_TEST_NO_DESTROY)
auvdive_plugin(auvdive_test_throwing test_throwing.cc)

if(TARGET test_plugin)
  add_dependencies(test_plugin auvdive_pd auvdive_test_failing auvdive_test_wrong_abi
    auvdive_test_no_destroy auvdive_test_throwing)
endif()
