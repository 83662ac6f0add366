# graspsim_common: what every layer may use: source locations and distributions, the YAML
# diagnostics layer, value ranges, the seed scheme, sha256, pinhole intrinsics, MJCF text.
# Depends on nothing else of ours.
find_package(OpenSSL REQUIRED)

add_library(graspsim_common
  json_reader.cc
  pinhole_intrinsics.cc
  sha256.cc
  source_loc.cc
  yaml_diagnostics.cc
)
target_include_directories(graspsim_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(graspsim_common PRIVATE ${GRASPSIM_WARNINGS})
target_link_libraries(graspsim_common PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json PRIVATE OpenSSL::Crypto)
