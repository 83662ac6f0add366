// What an episode lets an observer see as it runs: the world once it is built, each executed
// stage's start and end, each trajectory handed to the controller, every control step, and the
// result. record/ implements it to write a recording; runEpisode calls it from the episode's
// own thread, and an observer must not change the world.
#pragma once

#include <string>

#include "sim/scene.h"
#include "sim/trajectory.h"

namespace graspsim::runner {

struct EpisodeResult;
struct ExecutedStage;

class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  // The scene is compiled and the world at its initial state, before the first look.
  virtual void started(const sim::World& world) = 0;
  virtual void stageBegan(const std::string& stage, double sim_time) = 0;
  virtual void stageEnded(const ExecutedStage& stage) = 0;
  // The arm's trajectory of the stage that just began, starting at `sim_time`.
  virtual void planned(const std::string& stage, const sim::JointTrajectory& trajectory, double sim_time) = 0;
  // After control step `step` (counted from 1 over the episode).
  virtual void stepped(const sim::World& world, long step) = 0;
  virtual void finished(const EpisodeResult& result) = 0;
};

}  // namespace graspsim::runner
