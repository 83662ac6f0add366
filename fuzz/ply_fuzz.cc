// libFuzzer target: the PLY reader on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_common.h"
#include "perception/ply_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    graspsim::perception::parsePly(std::string(reinterpret_cast<const char*>(data), size), "fuzz.ply");
  } catch (const graspsim::perception::CloudIoError&) {
  } catch (const std::exception& e) {
    graspsim::fuzz::unexpected(e);
  }
  return 0;
}
