#include "runner/plugin_observers.h"

#include <fmt/format.h>
#include <graspsim/registry.h>

#include <cmath>

namespace graspsim::runner {

namespace {

constexpr FailureReason kReason = FailureReason::kObserverError;

std::vector<double> toStd(const sim::ArmVector& v) { return {v.data(), v.data() + v.size()}; }

WorldView viewOf(const sim::World& world, int target) {
  WorldView v;
  v.time = world.data()->time;
  v.q = toStd(world.armQ());
  v.qd = toStd(world.armQd());
  v.tcp = world.tcpPose();
  v.gripper_width = world.gripperWidth();
  const std::vector<scenario::ObjectInstance>& objects = world.scene().instance().objects;
  for (std::size_t i = 0; i < objects.size(); ++i) v.objects.push_back({objects[i].name, world.objectPose(static_cast<int>(i))});
  v.target = target;
  return v;
}

}  // namespace

PluginObservers::PluginObservers(const std::vector<std::string>& names, int target, EpisodeObserver* next)
    : target_(target), next_(next) {
  for (const std::string& name : names) {
    Entry& e = entries_.emplace_back();
    e.name = name;
    e.who = ExtensionIdentity::registered(ExtensionKind::kObserver, name);
    plugin_code_ = plugin_code_ || !e.who.origin.empty();
    try {
      guarded(e.who, kReason, [&] {
        e.observer = registry().makeObserver(name);
        e.interval = e.observer->stepInterval();
      });
    } catch (const PluginFailure& f) {
      fail(e, f.what());
      continue;
    }
    if (e.interval < 1) fail(e, fmt::format("{} answered a step interval of {}, not at least 1", e.who.text, e.interval));
  }
}

void PluginObservers::fail(Entry& e, const std::string& message) {
  e.observer.reset();
  if (!fault_) fault_ = message;
}

template <class Call>
void PluginObservers::each(Call&& call, long step) {
  for (Entry& e : entries_) {
    if (!e.observer || (step != 0 && step % e.interval != 0)) continue;  // no guard for steps it skips
    try {
      guarded(e.who, kReason, [&] { call(e); });
    } catch (const PluginFailure& f) {
      fail(e, f.what());
    }
  }
}

void PluginObservers::started(const sim::World& world) {
  const WorldView view = viewOf(world, target_);
  each([&](Entry& e) { e.observer->started(view); });
  if (next_) next_->started(world);
}

void PluginObservers::stageBegan(const std::string& stage, double sim_time) {
  if (plugin_code_) handlers_.emplace();
  each([&](Entry& e) { e.observer->stageBegan(stage, sim_time); });
  if (next_) next_->stageBegan(stage, sim_time);
}

void PluginObservers::stageEnded(const ExecutedStage& stage) {
  const ExecutedStageView view{stage.name, stage.ok, stage.start_s, stage.end_s, stage.comment};
  each([&](Entry& e) { e.observer->stageEnded(view); });
  handlers_.reset();
  if (next_) next_->stageEnded(stage);
}

void PluginObservers::planned(const std::string& stage, const sim::JointTrajectory& trajectory, double sim_time) {
  if (next_) next_->planned(stage, trajectory, sim_time);
}

void PluginObservers::stepped(const sim::World& world, long step) {
  std::optional<WorldView> view;  // built only on the steps an observer wants
  each(
      [&](Entry& e) {
        if (!view) view = viewOf(world, target_);
        e.observer->stepped(*view);
      },
      step);
  if (next_) next_->stepped(world, step);
}

void PluginObservers::finished(const EpisodeResult& result) {
  if (next_) next_->finished(result);
}

void PluginObservers::conclude(const sim::World& world, EpisodeResult& result) {
  const WorldView view = viewOf(world, target_);
  const std::string outcome = outcomeName(result.outcome());
  each([&](Entry& e) { e.observer->finished(outcome, view); });
  each([&](Entry& e) {
    std::map<std::string, double> metrics = e.observer->metrics();
    for (const auto& [key, value] : metrics) {
      if (key.empty() || !std::isfinite(value)) {
        throw PluginFailure(kReason, fmt::format("{} answered the metric '{}' = {}, not a named finite number",
                                                 e.who.text, key, value));
      }
    }
    result.plugins[e.name] = std::move(metrics);
  });
  if (!fault_) return;
  std::string message = *fault_;
  message += fmt::format("; the episode itself ended {}", outcome);
  if (result.failure) message += ": " + result.failure->text();
  result.failure = FailureCause{kReason, "", message};
}

}  // namespace graspsim::runner
