// libFuzzer target: `graspsim lint` on arbitrary bytes as a robot file (URDF or MJCF: tinyxml2,
// the URDF checks, the MJCF preparation and MuJoCo's compile). lintRobotFile reads a path, so
// each input is written to one file of this process first.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz/fuzz_common.h"
#include "robot_files/robot_lint.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("graspsim_lint_fuzz_" + std::to_string(getpid()) + ".xml")).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    graspsim::robot_files::lintRobotFile(path);  // every problem is a finding; nothing may throw
  } catch (const std::exception& e) {
    graspsim::fuzz::unexpected(e);
  }
  return 0;
}
