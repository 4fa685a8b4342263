# An outside project that uses an installed hitmm (see cmake/install.cmake):
#   cmake -S examples/cpp -B /tmp/example -DCMAKE_PREFIX_PATH=/where/hitmm/is/installed
#   cmake --build /tmp/example && /tmp/example/hitmm_example "two people shake hands" shake.json
cmake_minimum_required(VERSION 3.18)
project(hitmm_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hitmm REQUIRED)
add_executable(hitmm_example generate.cpp)
target_link_libraries(hitmm_example PRIVATE hitmm::hitmm)
