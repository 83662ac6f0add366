// libFuzzer target: the PCD reader on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_common.h"
#include "perception/pcd_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    graspsim::perception::parsePcd(std::string(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
  } catch (const graspsim::perception::CloudIoError&) {
  } catch (const std::exception& e) {
    graspsim::fuzz::unexpected(e);
  }
  return 0;
}
