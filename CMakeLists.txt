cmake_minimum_required(VERSION 3.25)
project(graspsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRASPSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GRASPSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# Every dependency comes from a Debian package (tools/setup installs them).
find_package(mujoco 2.2.2 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

# Strict warnings on our own targets only (not on third-party headers).
set(GRASPSIM_WARNINGS -Wall -Wextra -Wpedantic -Werror)
if(GRASPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the program finds models/ and scenarios/ when no absolute path is given.
set(GRASPSIM_SOURCE_DIR ${CMAKE_SOURCE_DIR})

add_subdirectory(perception)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(runner)
add_subdirectory(batch)
add_subdirectory(tools)

if(GRASPSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
