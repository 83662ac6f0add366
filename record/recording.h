// The recording of an episode (`graspsim run --record`): the state at every k-th control step,
// the events (stages, planned trajectories, the result) and a header that says what produced
// it. Read back by `graspsim replay` to render, plot and verify without simulating.
//
// File layout (integers little-endian):
//   "GSREC\r\n\x1a"                  8 bytes of magic (a text-mode copy breaks it visibly)
//   u32 format version, u32 n, n bytes of JSON: the header
//   blocks to the end of the file, each: u32 raw size, u32 compressed size, then one zstd frame
//   with its content checksum. A block holds whole records:
//     'S' i64 step, f64 time, nq qpos, nv qvel, nu ctrl (each f64 stored as its bits XOR the
//         previous step's: lossless, and zstd packs the unchanged high bytes), then for the left
//         and the right pad: u16 contacts, i32 geom of the first, f64 total normal force (N)
//     'E' u32 n, n bytes of JSON: an event; the last record of a complete recording is the
//         event {"type": "end"}
// Blocks are written as the episode runs, so a process that dies keeps what it wrote.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace graspsim::record {

constexpr uint32_t kFormatVersion = 1;

// A recording that cannot be read: the message names the file and the byte offset.
class RecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PadState {
  uint16_t contacts = 0;
  int32_t geom = -1;          // the other geom of the pad's first contact, -1 for none
  double normal_force = 0.0;  // N, summed over the pad's contacts
};

struct StepState {
  int64_t step = 0;  // control step, from 1
  double time = 0.0;
  std::vector<double> qpos, qvel, ctrl;
  std::array<PadState, 2> pads;  // left, right
};

struct Recording {
  nlohmann::json header;  // format_version, graspsim_version, scenario, scenario_sha256,
                          // model_sha256, seed, world_model, timestep, stride, nq, nv, nu, names
  std::vector<StepState> steps;
  std::vector<nlohmann::json> events;  // in order; each has "type" and "t" (sim time)
  bool complete = false;               // ends with the "end" event
};

// Appends records to a file in compressed blocks as they come.
class RecordingWriter {
 public:
  // Writes the magic and the header; throws std::runtime_error naming the file.
  RecordingWriter(const std::string& file, const nlohmann::json& header);
  ~RecordingWriter();  // flushes what is buffered (best effort; close() reports errors)
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  void step(const StepState& s);
  void event(const nlohmann::json& e);
  // Writes the end event and the last block; throws on a write error.
  void close();
  std::size_t bytesWritten() const { return written_; }

 private:
  void flush();
  std::string file_;
  int fd_ = -1;
  std::size_t nq_, nv_, nu_;
  std::string raw_;                // records not yet compressed
  std::vector<uint64_t> previous_;  // the last step's qpos, qvel, ctrl bits
  std::size_t written_ = 0;
  bool closed_ = false;
};

// Reads a whole recording. Throws RecordingError naming the file and byte offset for a bad
// magic, a format version newer than kFormatVersion, a header that is not the expected JSON,
// a block cut short, a block zstd cannot decode or whose checksum fails, and a malformed record.
// An incomplete recording (no end event: the episode's process died) is returned with
// complete = false.
Recording readRecording(const std::string& file);
// The same over bytes in memory; `name` stands for the file in messages.
Recording parseRecording(const std::string& bytes, const std::string& name);

}  // namespace graspsim::record
