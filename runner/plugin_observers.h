// The episode observers a scenario names (<graspsim/observer.h>), as one runner EpisodeObserver
// that also passes every event on to the episode's own observer (the recorder). A throw or a
// metric that is not finite is the episode's plugin_error (layer observer); that observer is
// not called again.
#pragma once

#include <graspsim/observer.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "extensions/plugins.h"
#include "runner/episode.h"
#include "runner/extensions.h"
#include "runner/observer.h"

namespace graspsim::runner {

class PluginObservers : public EpisodeObserver {
 public:
  // Fresh instances of `names` (a factory that throws is the fault); `next` may be null.
  PluginObservers(const std::vector<std::string>& names, int target, EpisodeObserver* next);

  void started(const sim::World& world) override;
  void stageBegan(const std::string& stage, double sim_time) override;
  void stageEnded(const ExecutedStage& stage) override;
  void planned(const std::string& stage, const sim::JointTrajectory& trajectory, double sim_time) override;
  void stepped(const sim::World& world, long step) override;
  // Passed on to `next` only: the plugins' finish is conclude(), before the result is final.
  void finished(const EpisodeResult& result) override;

  // Tells each observer the outcome, then reads its metrics into result.plugins; a fault (of
  // the whole episode, the first one) becomes the result's failure.
  void conclude(const sim::World& world, EpisodeResult& result);

 private:
  struct Entry {
    std::string name;
    ExtensionIdentity who;
    std::unique_ptr<Observer> observer;  // null once it failed
    int interval = 10;                   // its stepInterval()
  };
  // Calls `call`, guarded, on every observer still in the game (at control step `step`: those
  // whose interval it is; 0: all).
  template <class Call>
  void each(Call&& call, long step = 0);
  void fail(Entry& e, const std::string& message);

  std::vector<Entry> entries_;
  bool plugin_code_ = false;  // an observer is a plugin's: its calls may crash
  // Installed while a stage executes, so that an observer's call every control step costs no
  // system call (bench/RESULTS.md); nothing renders then.
  std::optional<extensions::CrashHandlers> handlers_;
  int target_;
  EpisodeObserver* next_;
  std::optional<std::string> fault_;
};

}  // namespace graspsim::runner
