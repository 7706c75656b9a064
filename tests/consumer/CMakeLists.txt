# A tiny downstream project: find_package(sitesim) from an install tree and
# load a scenario through the public API.
cmake_minimum_required(VERSION 3.22)
project(sitesim_consumer LANGUAGES CXX)
find_package(sitesim REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE sitesim::activities)
