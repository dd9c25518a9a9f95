# FindCSDP: the CSDP semidefinite-programming library (Debian: libsdp-dev),
# which ships no CMake package of its own. Used by the build and installed
# with auvdive's package, so that a consumer of the static observer library
# re-creates the same link target.
#
# Defines
#   csdp::csdp        imported target: link only (libsdp, LAPACK, libm)
#   CSDP_INCLUDE_DIRS the directory holding CSDP's headers (declarations.h;
#                     CSDP_INCLUDE_DIR/csdp)
#   CSDP_DEFINITIONS  the definitions CSDP's headers need (NOSHORTS: Debian's
#                     libsdp is built with it; without it the index types in
#                     the headers do not match the library)
#   CSDP_FOUND
#
# csdp::csdp carries no include path or definitions on purpose: CSDP's
# header directory holds generic names (index.h, parameters.h) and NOSHORTS
# is a bare macro, so only the source files that include CSDP's headers
# get them (see CMakeLists.txt).
find_library(CSDP_LIBRARY NAMES sdp)
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
set(CSDP_INCLUDE_DIRS ${CSDP_INCLUDE_DIR}/csdp)
set(CSDP_DEFINITIONS NOSHORTS)
find_package(LAPACK QUIET)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CSDP REQUIRED_VARS CSDP_LIBRARY CSDP_INCLUDE_DIR LAPACK_FOUND)
mark_as_advanced(CSDP_LIBRARY CSDP_INCLUDE_DIR)

if(CSDP_FOUND AND NOT TARGET csdp::csdp)
  add_library(csdp::csdp INTERFACE IMPORTED)
  target_link_libraries(csdp::csdp INTERFACE ${CSDP_LIBRARY} LAPACK::LAPACK m)
endif()
