cmake_minimum_required(VERSION 3.25)
project(auvdive VERSION 0.1.0 LANGUAGES C CXX)

# One build for the testbed: per-area static libraries, the `auvdive`
# program, GoogleTest suites (ctest) and Google Benchmark programs.
# `cmake --install` installs the libraries, their headers and the CMake
# package `auvdive` (cmake/auvdive_install.cmake).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AUVDIVE_WERROR "Treat warnings as errors (CI)" OFF)
option(AUVDIVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AUVDIVE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(AUVDIVE_BUILD_BENCH "Build the Google Benchmark programs" ON)
# OFF: the controllers alone, without MuJoCo, OSMesa, PLplot, yaml-cpp etc.
option(AUVDIVE_BUILD_TESTBED "Build the testbed (src/) and the auvdive program" ON)
# The Python module `auvdive` (python/): needs the testbed, pybind11 and
# Python 3's development files (scripts/setup installs them; a missing one
# stops the configuration rather than silently dropping the module and its tests).
option(AUVDIVE_BUILD_PYTHON "Build the Python module auvdive (python/)" ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)

add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
if(AUVDIVE_WERROR)
  add_compile_options(-Werror)
endif()
if(AUVDIVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 under the sanitizers reports false -Wmaybe-uninitialized inside
  # libstdc++ (std::regex's std::function states); the warning stays on in
  # the normal build, which -Werror checks.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# --- dependencies: every one a Debian 12 package (scripts/setup) ----------
# controllers/
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(CSDP REQUIRED)  # cmake/FindCSDP.cmake: csdp::csdp (link only)
# src/ and the program
if(AUVDIVE_BUILD_TESTBED)
  find_package(yaml-cpp REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(mujoco 2.2 REQUIRED)
  find_package(Threads REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
endif()

# --- one static library per area -------------------------------------------
# auvdive_area(NAME DIR DEPS... [PRIVATE DEPS...]): every .cc in DIR becomes
# libauvdive_NAME; DEPS are public (the area's headers include them),
# those after PRIVATE only its .cc files use (a static library still
# passes them on to the link). DIR's headers are installed under
# include/auvdive/DIR (cmake/auvdive_install.cmake).
function(auvdive_area name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cc)
  if(sources)
    add_library(auvdive_${name} STATIC ${sources})
    # the Python module links the libraries into a shared object
    if(AUVDIVE_BUILD_PYTHON)
      set_target_properties(auvdive_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
    target_include_directories(auvdive_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
    target_link_libraries(auvdive_${name} PUBLIC ${ARGN})
  else()
    add_library(auvdive_${name} INTERFACE)
    target_include_directories(auvdive_${name} INTERFACE $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}>)
    target_link_libraries(auvdive_${name} INTERFACE ${ARGN})
  endif()
  set_property(TARGET auvdive_${name} PROPERTY AUVDIVE_HEADER_DIR ${dir})
endfunction()

# controllers/: Eigen and their solvers only. No MuJoCo, no files, no clocks.
auvdive_area(dive_model controllers/dive_model Eigen3::Eigen)
auvdive_area(observer controllers/observer auvdive_dive_model PRIVATE csdp::csdp)
# CSDP's headers and the NOSHORTS they need reach only the files that
# include them: the wrapper (sdp.h itself is plain Eigen) and its test,
# which calls CSDP's initparams.
set_source_files_properties(controllers/observer/sdp.cc tests/observer/sdp_test.cc PROPERTIES
  COMPILE_OPTIONS "-isystem;${CSDP_INCLUDE_DIRS}"
  COMPILE_DEFINITIONS "${CSDP_DEFINITIONS}")
auvdive_area(mpc controllers/mpc auvdive_dive_model PRIVATE NLopt::nlopt)  # npc.cc only
auvdive_area(baseline controllers/baseline auvdive_dive_model)
auvdive_area(heading controllers/heading)
add_library(auvdive_controllers INTERFACE)
target_link_libraries(auvdive_controllers INTERFACE
  auvdive_dive_model auvdive_observer auvdive_mpc auvdive_baseline auvdive_heading)
add_library(auvdive::controllers ALIAS auvdive_controllers)

# src/: the testbed. src/plant (the Plant interface and the paper plant) is
# Eigen only and the controllers' tests run against it, so it is built
# without the testbed too (then for the tests only, not installed).
auvdive_area(plant src/plant auvdive_dive_model)
if(AUVDIVE_BUILD_TESTBED)
  auvdive_area(ocean src/ocean Eigen3::Eigen)
  auvdive_area(report src/report PRIVATE PkgConfig::PLPLOT)  # plot.cc only
  auvdive_area(physics src/physics auvdive_plant auvdive_ocean auvdive_dive_model auvdive_heading mujoco::mujoco
    PRIVATE Threads::Threads)
  auvdive_area(sim src/sim auvdive_plant auvdive_ocean auvdive_physics auvdive_controllers
    auvdive_report yaml-cpp nlohmann_json::nlohmann_json PRIVATE Threads::Threads
    ${CMAKE_DL_LIBS})  # dlopen: plugin_controller.cc
  auvdive_area(render src/render auvdive_sim auvdive_physics auvdive_ocean mujoco::mujoco
    PRIVATE PkgConfig::OSMESA PkgConfig::PNG)
  add_library(auvdive_core INTERFACE)
  target_link_libraries(auvdive_core INTERFACE
    auvdive_plant auvdive_ocean auvdive_physics auvdive_sim auvdive_render auvdive_report)
  add_library(auvdive::testbed ALIAS auvdive_core)

  file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cc)
  add_executable(auvdive ${app_sources})
  target_link_libraries(auvdive PRIVATE auvdive_core auvdive_controllers CLI11::CLI11)
  target_compile_definitions(auvdive PRIVATE AUVDIVE_VERSION="${PROJECT_VERSION}"
    AUVDIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()

# --- tests: one executable per area, tests/<area>/*_test.cc ---------------
if(AUVDIVE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB test_areas LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*)
  foreach(area_dir ${test_areas})
    if(IS_DIRECTORY ${area_dir})
      get_filename_component(area ${area_dir} NAME)
      file(GLOB test_sources CONFIGURE_DEPENDS ${area_dir}/*_test.cc)
      # Without the testbed only the suites of built areas remain.
      if(NOT AUVDIVE_BUILD_TESTBED AND NOT (TARGET auvdive_${area} AND NOT area STREQUAL "sim"))
        set(test_sources "")
      endif()
      if(test_sources)
        add_executable(test_${area} ${test_sources})
        # A suite links its own area's library (so one area's work in
        # progress does not stop another's tests from building); tests/app
        # and tests/sim drive the whole program.
        if(TARGET auvdive_${area} AND NOT area STREQUAL "sim")
          target_link_libraries(test_${area} PRIVATE auvdive_${area} auvdive_plant)
        else()
          target_link_libraries(test_${area} PRIVATE auvdive_core auvdive_controllers)
          add_dependencies(test_${area} auvdive)
        endif()
        target_link_libraries(test_${area} PRIVATE GTest::gtest GTest::gtest_main GTest::gmock)
        target_compile_definitions(test_${area} PRIVATE
          AUVDIVE_BINARY="${CMAKE_BINARY_DIR}/auvdive"
          AUVDIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
        gtest_discover_tests(test_${area} DISCOVERY_MODE PRE_TEST
          WORKING_DIRECTORY ${CMAKE_BINARY_DIR} PROPERTIES TIMEOUT 600)
      endif()
    endif()
  endforeach()
endif()

# --- example controller plugins (after the tests: test_plugin needs them) ---
if(AUVDIVE_BUILD_TESTBED)
  add_subdirectory(examples/plugins)
endif()

# --- the Python module (build/python) and its pytest suite ------------------
if(AUVDIVE_BUILD_TESTBED AND AUVDIVE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# --- benchmarks: bench/*.cc, built but not run by the tests ---------------
if(AUVDIVE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cc)
  # bench/<area>_bench.cc links that area's library (and the paper model).
  foreach(src ${bench_sources})
    get_filename_component(name ${src} NAME_WE)
    string(REGEX REPLACE "_bench$" "" area ${name})
    if(NOT AUVDIVE_BUILD_TESTBED AND NOT TARGET auvdive_${area})
      continue()  # needs the testbed
    endif()
    add_executable(${name} ${src})
    if(TARGET auvdive_${area})
      target_link_libraries(${name} PRIVATE auvdive_${area} auvdive_plant benchmark::benchmark)
    else()
      target_link_libraries(${name} PRIVATE auvdive_core auvdive_controllers benchmark::benchmark)
    endif()
    target_compile_definitions(${name} PRIVATE AUVDIVE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endforeach()
endif()

# --- install rules and the CMake package; its consumer test ----------------
include(auvdive_install)
if(AUVDIVE_BUILD_TESTS)
  add_subdirectory(tests/package)
endif()
