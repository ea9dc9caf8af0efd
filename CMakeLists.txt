cmake_minimum_required(VERSION 3.22)
project(relayfleet VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the planner and simulator are benchmarked, and -O0 misleads.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# -ffp-contract=off keeps floating point bitwise reproducible across flags (no fused multiply-add).
# -Wno-restrict: g++ 12 warns falsely on std::string concatenation at -O2 (GCC bug 105651).
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                    -ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()
# Assertions stay on in every build: they guard invariants, and they are cheap.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")

# CI builds with RELAYFLEET_WERROR (tools/build.sh with WERROR=1): a warning fails the build.
option(RELAYFLEET_WERROR "Treat compiler warnings as errors" OFF)
if(RELAYFLEET_WERROR)
  add_compile_options(-Werror)
endif()

option(RELAYFLEET_BUILD_TESTS "Build the Catch2 test suite" ON)

# The sanitizer build and the fuzz build (docs/reliability.md): tools/test.sh --sanitize and
# tools/fuzz.sh share one clang build folder, build-sanitize/, in which everything is compiled
# once with AddressSanitizer + UndefinedBehaviorSanitizer (any UB aborts) and, with
# RELAYFLEET_FUZZ, with libFuzzer's coverage instrumentation; the fuzz targets link libFuzzer.
option(RELAYFLEET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RELAYFLEET_FUZZ "Build the libFuzzer targets (clang; implies RELAYFLEET_SANITIZE)" OFF)
if(RELAYFLEET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RELAYFLEET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(RELAYFLEET_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(RELAYFLEET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The Python module (docs/python.md) is built when Python 3 and pybind11 are found, but not in
# the sanitizer build (a module loaded by an uninstrumented interpreter cannot use ASan). Its
# libraries are then compiled as position-independent code; -fno-semantic-interposition keeps
# the inlining of a position-dependent build, and floating point is unchanged (-ffp-contract=off).
# tools/build.sh names Debian's /usr/bin/python3 (Python3_EXECUTABLE), where python3-numpy is.
option(RELAYFLEET_PYTHON "Build the Python module when Python 3 and pybind11 are found" ON)
set(RELAYFLEET_WITH_PYTHON OFF)
if(RELAYFLEET_PYTHON AND NOT RELAYFLEET_SANITIZE)
  find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(RELAYFLEET_WITH_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-fno-semantic-interposition)
    endif()
    message(STATUS "relayfleet: the Python module for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "relayfleet: no Python module (needs Python 3 development files and pybind11)")
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# The renderer uses OpenCV for text on frames and colour conversion, and libpng for PNG files
# (docs/renderer.md); the planner uses neither. OpenCV's image codecs are not linked: they load
# some 120 shared libraries, which cost every command about 0.1 s at start.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
find_package(box2d REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)

if(RELAYFLEET_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
  add_subdirectory(tests)
endif()
