# A consumer of an installed otgen: cmake -S . -B B -DCMAKE_PREFIX_PATH=<otgen's prefix>
cmake_minimum_required(VERSION 3.25)
project(otgen_consumer_find_package LANGUAGES CXX)

find_package(otgen 0.1 REQUIRED)
add_executable(plan_move ${CMAKE_CURRENT_SOURCE_DIR}/../plan_move.cpp)
target_link_libraries(plan_move PRIVATE otgen::runtime)
