#include "runner/episode.h"

#include <malloc.h>

#include <string>

namespace graspsim::runner {

nlohmann::json FailureCause::toJson() const {
  return {{"layer", layerName(layer())}, {"reason", reasonName(reason)}, {"stage", stage}, {"message", message}};
}

namespace {
// A task tree without its compute times, which vary from run to run.
void withoutTimes(nlohmann::json& node) {
  node.erase("time_ms");
  for (nlohmann::json& child : node["children"]) withoutTimes(child);
}
}  // namespace

nlohmann::json toJson(const EpisodeResult& r, bool with_timings) {
  nlohmann::json j;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["outcome"] = outcomeName(r.outcome());
  j["success"] = r.success();
  j["message"] = r.message();
  j["failure"] = r.failure ? r.failure->toJson() : nlohmann::json();
  j["sim_time_s"] = r.sim_time_s;
  j["metrics"] = r.metrics;
  if (!r.plugins.empty()) j["plugins"] = r.plugins;
  nlohmann::json stages = nlohmann::json::array();
  for (const ExecutedStage& s : r.stages) {
    stages.push_back(
        {{"name", s.name}, {"ok", s.ok}, {"start_s", s.start_s}, {"end_s", s.end_s}, {"comment", s.comment}});
  }
  j["stages"] = stages;
  if (!r.model_notes.empty()) j["model_notes"] = r.model_notes;
  if (!r.perception.is_null()) j["perception"] = r.perception;
  if (!r.attempts.is_null()) j["attempts"] = r.attempts;
  if (!r.task.is_null()) {
    j["task"] = r.task;
    if (!with_timings) withoutTimes(j["task"]);
  }
  if (with_timings) {
    j["wall_time_s"] = r.wall_time_s;
    j["timings_ms"] = r.timings_ms;
  }
  return j;
}

void keepFreedMemory() {
  // Fixed thresholds also turn off glibc's adaptive ones. 32 MiB is the largest mmap threshold
  // glibc allows: larger blocks are mapped and unmapped whatever is set.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace graspsim::runner
