# A project outside vmbeam that uses its installed package: find_package(vmbeam) and one
# target_link_libraries, as the README's "Installing the library" shows.
cmake_minimum_required(VERSION 3.25)
project(vmbeam_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(vmbeam 0.1 REQUIRED CONFIG)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE vmbeam::dynamics)
