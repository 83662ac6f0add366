# An outside project that uses an installed graspsim:
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build-embed
#   build-embed/run_seeds pick_cylinder 1-5
cmake_minimum_required(VERSION 3.25)
project(graspsim_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(graspsim 0.1 REQUIRED)

add_executable(run_seeds run_seeds.cc)
target_link_libraries(run_seeds PRIVATE graspsim::graspsim)
