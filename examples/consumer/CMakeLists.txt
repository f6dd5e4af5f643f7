# A program outside the tiltsim tree that uses the installed library through its CMake package:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<tiltsim's install prefix>
#   cmake --build build-consumer && build-consumer/consumer <prefix>/share/tiltsim/scenarios/hover.yaml
cmake_minimum_required(VERSION 3.20)
project(tiltsim_consumer LANGUAGES CXX)

find_package(tiltsim 0.2 REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE tiltsim::core)
