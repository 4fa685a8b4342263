cmake_minimum_required(VERSION 3.18)
project(hitmm VERSION 0.1.0 LANGUAGES CXX)

option(HITMM_BUILD_TESTS "Build the C++ tests and register the Python and Blender tests" ON)
option(HITMM_BUILD_PYTHON "Build the _hitmm Python module" ON)
option(HITMM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer; with clang also the libFuzzer targets (fuzz/)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

if(HITMM_SANITIZE)
  # scripts/sanitize.sh: a separate build tree for the sanitizer runs of the C++ tests and fuzzers.
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
  # Line tables only: the reports keep file:line while the tree stays small on a small disk (full -g
  # over the torch headers filled the disk of a CI machine).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-gline-tables-only -fsanitize=fuzzer-no-link)
  else()
    add_compile_options(-g1)
  endif()
endif()

# Every dependency comes from Debian's packages; nothing is downloaded at configure time.
find_package(Torch REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)

include(GNUInstallDirs)
# Where the Python package is assembled (bindings/) and where hitmm export finds it (native/).
set(HITMM_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
add_subdirectory(native)
include(cmake/install.cmake)
if(HITMM_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()
if(HITMM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HITMM_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_subdirectory(fuzz)
endif()
