#include "record/verify.h"

#include <fmt/format.h>

#include <bit>
#include <span>

#include "record/recorder.h"

namespace graspsim::record {

namespace {

struct Stop {};  // thrown by the comparison at the first difference: the episode need not go on

// A sink that compares what the episode records now with the recording, record by record.
class CompareSink : public RecordSink {
 public:
  CompareSink(const Recording& rec, VerifyResult& out) : rec_(rec), out_(out) {}

  void begin(const nlohmann::json& header) override {
    for (const char* key : {"nq", "nv", "nu", "timestep", "stride"}) {
      if (header.at(key) != rec_.header.value(key, nlohmann::json())) {
        differ(fmt::format("the header's '{}': recorded {}, now {}", key, rec_.header.value(key, nlohmann::json()).dump(),
                           header.at(key).dump()));
      }
    }
  }

  void step(const StepState& now) override {
    if (next_step_ >= rec_.steps.size()) {
      differ(fmt::format("step {} (t = {:.3f} s): the recording ends before it{}", now.step, now.time, incomplete()));
    }
    const StepState& was = rec_.steps[next_step_++];
    const std::string where = fmt::format("step {} (t = {:.3f} s)", was.step, was.time);
    if (was.step != now.step) differ(fmt::format("{}: the step recorded next is {}, now {}", where, was.step, now.step));
    compare(where, "time", nullptr, {&was.time, 1}, {&now.time, 1});
    compare(where, "qpos", "qpos_names", was.qpos, now.qpos);
    compare(where, "qvel", "qvel_names", was.qvel, now.qvel);
    compare(where, "ctrl", "ctrl_names", was.ctrl, now.ctrl);
    for (std::size_t p = 0; p < 2; ++p) {
      const PadState &a = was.pads[p], &b = now.pads[p];
      if (a.contacts != b.contacts || a.geom != b.geom ||
          std::bit_cast<uint64_t>(a.normal_force) != std::bit_cast<uint64_t>(b.normal_force)) {
        differ(fmt::format("{}: the {} pad's contacts: recorded {} on geom {} with {} N, now {} on geom {} with {} N",
                           where, p == 0 ? "left" : "right", a.contacts, a.geom, a.normal_force, b.contacts, b.geom,
                           b.normal_force));
      }
    }
    ++out_.steps_compared;
  }

  void event(const nlohmann::json& now) override {
    if (next_event_ >= rec_.events.size()) {
      differ("event " + now.dump().substr(0, 200) + ": the recording ends before it" + incomplete());
    }
    const nlohmann::json& was = rec_.events[next_event_++];
    // The task tree holds compute times (wall clock); everything else must be equal.
    nlohmann::json a = was, b = now;
    a.erase("task");
    b.erase("task");
    if (a.dump() != b.dump()) {
      differ(fmt::format("event {} ('{}' at t = {}): recorded {}, now {}", next_event_ - 1, was.value("type", ""),
                         was.value("t", 0.0), a.dump().substr(0, 300), b.dump().substr(0, 300)));
    }
    ++out_.events_compared;
  }

  // Whether the whole recording was matched (the end event is the recording's, not the run's).
  bool exhausted() const {
    return next_step_ == rec_.steps.size() && next_event_ + 1 == rec_.events.size() && rec_.complete;
  }
  std::size_t stepsLeft() const { return rec_.steps.size() - next_step_; }

 private:
  void compare(const std::string& where, const char* field, const char* names, std::span<const double> was,
               std::span<const double> now) {
    if (was.size() != now.size()) {
      differ(fmt::format("{}: {} has {} values recorded, {} now", where, field, was.size(), now.size()));
    }
    for (std::size_t i = 0; i < was.size(); ++i) {
      const uint64_t a = std::bit_cast<uint64_t>(was[i]), b = std::bit_cast<uint64_t>(now[i]);
      if (a == b) continue;
      std::string label;
      if (names && rec_.header.contains(names) && i < rec_.header[names].size()) {
        label = " '" + rec_.header[names][i].get<std::string>() + "'";
      }
      differ(fmt::format("{}: {}[{}]{}: recorded {:.17g} ({:#018x}), now {:.17g} ({:#018x}), {:.3g} apart", where,
                         field, i, label, was[i], a, now[i], b, now[i] - was[i]));
    }
  }
  std::string incomplete() const {
    return rec_.complete ? ""
                         : fmt::format(" (the recording is incomplete: its process died; the {} states and {} events "
                                       "it holds all matched)",
                                       out_.steps_compared, out_.events_compared);
  }
  [[noreturn]] void differ(std::string what) {
    out_.difference = std::move(what);
    throw Stop{};
  }

  const Recording& rec_;
  VerifyResult& out_;
  std::size_t next_step_ = 0, next_event_ = 0;
};

}  // namespace

VerifyResult verifyRecording(const Recording& recording, const scenario::Scenario& scenario) {
  VerifyResult out;
  const uint64_t seed = recording.header.at("seed").get<uint64_t>();
  const runner::WorldSource world = recording.header.value("world_model", "perception") == "ground_truth"
                                        ? runner::WorldSource::kGroundTruth
                                        : runner::WorldSource::kPerception;
  CompareSink sink(recording, out);
  Recorder recorder(sink, scenario, seed, world, {.stride = recording.header.value("stride", 1)});
  try {
    runner::runEpisode(scenario, seed, {.capture = false, .world = world, .observer = &recorder});
  } catch (const Stop&) {
    return out;
  }
  if (!sink.exhausted()) {
    out.difference = fmt::format("the episode ended now with {} recorded states not reached", sink.stepsLeft());
    return out;
  }
  out.identical = true;
  return out;
}

}  // namespace graspsim::record
