# Install rules and the exported CMake package, so that an outside project
# does
#
#   find_package(auvdive REQUIRED)          # or COMPONENTS controllers
#   target_link_libraries(app PRIVATE auvdive::controllers auvdive::testbed)
#
# Layout under the prefix:
#   include/auvdive/controllers/...  include/auvdive/src/<area>/...
#     (the source tree's layout, so the headers' own "controllers/mpc/qp.h"
#     and "src/plant/plant.h" includes resolve; the targets add
#     include/auvdive to the include path)
#   lib/libauvdive_<area>.a         one static library per area, as built
#   lib/cmake/auvdive/              auvdiveConfig.cmake, its version file,
#                                   one targets file per component, FindCSDP
#   bin/auvdive                     the program (with the testbed)
#
# Components: `controllers` (auvdive::controllers: observers with the CSDP
# LMI, PC-NMOL, NPC with NLopt, PID, the diving model; Eigen3, NLopt, CSDP
# and LAPACK) and `testbed` (auvdive::testbed: src/ plant, ocean, physics,
# sim, render, report; MuJoCo, yaml-cpp, nlohmann_json, PLplot, OSMesa,
# libpng, Threads). The per-area libraries stay separate archives behind
# the two interface targets (auvdive::mpc, auvdive::sim, ...: the area
# name): each is compiled once for the build, its tests and the package,
# and CMake orders the static link from the areas' own dependencies.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(AUVDIVE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/auvdive)
set(AUVDIVE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/auvdive)

# auvdive_install_component(COMPONENT TARGETS...): installs the targets,
# the headers of the areas among them and the export set
# auvdive<Component>Targets.cmake; a target auvdive_X is exported as
# auvdive::X.
function(auvdive_install_component component)
  foreach(target ${ARGN})
    get_target_property(export_name ${target} EXPORT_NAME)
    if(NOT export_name)
      string(REGEX REPLACE "^auvdive_" "" export_name ${target})
      set_property(TARGET ${target} PROPERTY EXPORT_NAME ${export_name})
    endif()
    get_target_property(header_dir ${target} AUVDIVE_HEADER_DIR)
    if(header_dir)
      install(DIRECTORY ${CMAKE_SOURCE_DIR}/${header_dir}/
        DESTINATION ${AUVDIVE_INSTALL_INCLUDEDIR}/${header_dir}
        COMPONENT ${component} FILES_MATCHING PATTERN "*.h")
    endif()
  endforeach()
  string(SUBSTRING ${component} 0 1 head)
  string(SUBSTRING ${component} 1 -1 tail)
  string(TOUPPER ${head} head)
  set(set_name auvdive${head}${tail}Targets)  # auvdiveControllersTargets
  install(TARGETS ${ARGN} EXPORT ${set_name} COMPONENT ${component}
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${AUVDIVE_INSTALL_INCLUDEDIR})
  install(EXPORT ${set_name} NAMESPACE auvdive::
    DESTINATION ${AUVDIVE_INSTALL_CMAKEDIR} COMPONENT ${component})
endfunction()

# controllers/interfaces.h and the plugin ABI controllers/controller_plugin.h
# belong to no area; they go with the controllers. The plugin header is
# also installed as include/auvdive/controller_plugin.h, for a plugin built
# with -I <prefix>/include/auvdive (or <auvdive/controller_plugin.h>).
install(FILES ${CMAKE_SOURCE_DIR}/controllers/interfaces.h
  ${CMAKE_SOURCE_DIR}/controllers/controller_plugin.h
  DESTINATION ${AUVDIVE_INSTALL_INCLUDEDIR}/controllers COMPONENT controllers)
install(FILES ${CMAKE_SOURCE_DIR}/controllers/controller_plugin.h
  DESTINATION ${AUVDIVE_INSTALL_INCLUDEDIR} COMPONENT controllers)
auvdive_install_component(controllers
  auvdive_controllers auvdive_dive_model auvdive_observer auvdive_mpc auvdive_baseline
  auvdive_heading)
if(AUVDIVE_BUILD_TESTBED)
  set_property(TARGET auvdive_core PROPERTY EXPORT_NAME testbed)
  auvdive_install_component(testbed
    auvdive_core auvdive_plant auvdive_ocean auvdive_physics auvdive_sim auvdive_render
    auvdive_report auvdive)
endif()

configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/auvdiveConfig.cmake.in
  ${CMAKE_BINARY_DIR}/auvdiveConfig.cmake INSTALL_DESTINATION ${AUVDIVE_INSTALL_CMAKEDIR})
# 0.y: a minor version may break the interface.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/auvdiveConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/auvdiveConfig.cmake ${CMAKE_BINARY_DIR}/auvdiveConfigVersion.cmake
  ${CMAKE_SOURCE_DIR}/cmake/FindCSDP.cmake
  DESTINATION ${AUVDIVE_INSTALL_CMAKEDIR} COMPONENT controllers)
