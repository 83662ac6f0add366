add_library(graspsim_sim
  mujoco_version.cc
  scenario.cc
)
target_include_directories(graspsim_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_sim PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_sim
  PUBLIC mujoco::mujoco Eigen3::Eigen
  PRIVATE yaml-cpp PkgConfig::OSMESA)
