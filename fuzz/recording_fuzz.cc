// libFuzzer target: the recording reader (record/recording.h) on arbitrary bytes.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_common.h"
#include "record/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    graspsim::record::parseRecording(std::string(reinterpret_cast<const char*>(data), size), "fuzz.rec");
  } catch (const graspsim::record::RecordingError&) {
  } catch (const std::exception& e) {
    graspsim::fuzz::unexpected(e);
  }
  return 0;
}
