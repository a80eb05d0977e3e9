# A project outside vfbeam's tree that uses the installed package (tests/install/install_test.cmake
# builds and runs it).
cmake_minimum_required(VERSION 3.20)
project(vfbeam_consumer LANGUAGES CXX)
find_package(vfbeam 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE vfbeam::solvers)
