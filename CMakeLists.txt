cmake_minimum_required(VERSION 3.25)
project(graspsim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# Every library of ours goes into libgraspsim.so.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRASPSIM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRASPSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GRASPSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(GRASPSIM_TSAN "Build with ThreadSanitizer (the tsan preset)" OFF)
option(GRASPSIM_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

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
# urdfdom's CMake config in Debian 12 exports no usable targets: its pkg-config file (sim reads
# URDF robots, the planner URDF chains).
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET GLOBAL urdfdom)

# Strict warnings on our own targets only (not on third-party headers).
set(GRASPSIM_WARNINGS -Wall -Wextra -Wpedantic -Werror)
if(GRASPSIM_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRASPSIM_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GRASPSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(GRASPSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the program finds models/ and scenarios/ when no absolute path is given.
set(GRASPSIM_SOURCE_DIR ${CMAKE_SOURCE_DIR})

# Generated public headers (graspsim/version.h, from api/version.h.in).
set(GRASPSIM_GENERATED_INCLUDE ${CMAKE_BINARY_DIR}/include)
configure_file(api/version.h.in ${GRASPSIM_GENERATED_INCLUDE}/graspsim/version.h @ONLY)

add_subdirectory(common)
add_subdirectory(scenario)
add_subdirectory(robot_files)
add_subdirectory(perception)
add_subdirectory(extensions)
add_subdirectory(sim)
add_subdirectory(planner)
add_subdirectory(runner)
add_subdirectory(record)
add_subdirectory(suite)
add_subdirectory(results)
add_subdirectory(batch)
add_subdirectory(api)
add_subdirectory(cli)
# The build tree's share/graspsim, like an installed prefix's (graspsim::dataDir), links to the
# source tree's bundled folders.
foreach(folder models scenarios suites)
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/share/graspsim)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${folder} ${CMAKE_BINARY_DIR}/share/graspsim/${folder} SYMBOLIC)
endforeach()
if(GRASPSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()

if(GRASPSIM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASPSIM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
