// Records an episode as it runs: an EpisodeObserver (runner/observer.h) that turns it into the
// records of a recording (record/recording.h): every `stride`-th control step and the last of
// each stage, each stage's start and end, each planned arm trajectory and the result with its
// task tree. A sink takes them: a file (FileSink), or record/verify's comparison.
//
//   record::FileSink file(dir / "recording");
//   record::Recorder recorder(file, scenario, seed, world_source, {.stride = 1});
//   runner::EpisodeResult r = runner::runEpisode(scenario, seed, {.observer = &recorder});
//   file.close();  // throws on a write error
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "record/recording.h"
#include "runner/run_episode.h"

namespace graspsim::record {

struct RecorderOptions {
  int stride = 1;  // every stride-th control step (the last step of each stage always)
};

// The header of a recording of `scenario` and `seed` over the world's compiled model.
nlohmann::json recordingHeader(const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world_source,
                               const sim::World& world, int stride);
// SHA-256 of the compiled model (MuJoCo's MJB bytes): equal models, equal hashes.
std::string modelSha256(const mjModel* m);
// The state of the world after a control step, into `out` (its buffers reused).
void stepState(const sim::World& world, long step, StepState& out);

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  virtual void begin(const nlohmann::json& header) = 0;
  virtual void step(const StepState& s) = 0;
  virtual void event(const nlohmann::json& e) = 0;
};

// Writes the records to a recording file, created when the episode starts. A write that fails
// (a full disk) stops the recording, not the episode: close() reports it.
class FileSink : public RecordSink {
 public:
  explicit FileSink(std::string file) : file_(std::move(file)) {}
  void begin(const nlohmann::json& header) override;
  void step(const StepState& s) override;
  void event(const nlohmann::json& e) override;
  // Writes the end and the last block; throws std::runtime_error naming the file for this or
  // an earlier write error (what was written before it stays readable).
  void close();
  std::size_t bytesWritten() const { return writer_ ? writer_->bytesWritten() : 0; }

 private:
  template <class Write>
  void guarded(Write write);
  std::string file_;
  std::unique_ptr<RecordingWriter> writer_;
  std::string error_;  // the first write error
};

class Recorder : public runner::EpisodeObserver {
 public:
  Recorder(RecordSink& sink, const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world_source,
           RecorderOptions options = {});

  void started(const sim::World& world) override;
  void stageBegan(const std::string& stage, double sim_time) override;
  void stageEnded(const runner::ExecutedStage& stage) override;
  void planned(const std::string& stage, const sim::JointTrajectory& trajectory, double sim_time) override;
  void stepped(const sim::World& world, long step) override;
  void finished(const runner::EpisodeResult& result) override;

 private:
  RecordSink& sink_;
  const scenario::Scenario& scenario_;
  uint64_t seed_;
  runner::WorldSource world_source_;
  RecorderOptions options_;
  void write(long step);
  const sim::World* world_ = nullptr;
  long last_step_ = 0, last_written_ = 0;
  StepState state_;  // reused: a step allocates nothing
};

}  // namespace graspsim::record
