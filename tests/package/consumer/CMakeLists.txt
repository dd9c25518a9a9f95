# An outside project using the installed auvdive package (the package test,
# tests/package/check_package.cmake, builds it against a scratch install).
cmake_minimum_required(VERSION 3.25)
project(auvdive_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(auvdive 0.1 REQUIRED COMPONENTS controllers testbed)

add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE auvdive::controllers auvdive::testbed)
