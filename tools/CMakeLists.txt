add_executable(graspsim main.cc)
target_compile_options(graspsim PRIVATE ${GRASPSIM_WARNINGS})
target_compile_definitions(graspsim PRIVATE GRASPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(graspsim PRIVATE graspsim_sim graspsim_perception graspsim_planner
  CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
