// A plugin's stage types in a custom task tree: the public stages (<graspsim/stage.h>) as stages
// of the task core. What a plugin's stage proposes is checked before the planner uses it; a
// throw or a malformed answer is the plan's PluginStageFault, which ends the episode with
// plugin_error (layer planning), a motion through an obstacle is only a failure of the stage.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/stages/robot_stages.h"
#include "planner/task/stage.h"
#include "scenario/task.h"

namespace graspsim::runner {

// The first thing a plugin's stage did wrong in a plan, for the episode's failure.
struct PluginStageFault {
  std::optional<std::string> message;  // "stage 'shake': the stage type 'wiggle' (of /x/libw.so) threw: ..."
  std::string stage;                   // its name in the tree
};

// The stage `spec` (a plugin's type) as a task-core stage over `ctx`; a generator spawns its
// states in the scene of `current`, the state the task starts in. Throws PluginFailure when the
// plugin's factory throws or makes nothing of the declared role.
std::unique_ptr<planner::task::Stage> makePluginStage(const scenario::StageSpec& spec,
                                                       planner::stages::StageContext& ctx,
                                                       const planner::task::InterfaceState& current,
                                                       std::vector<double> home, PluginStageFault& fault);

}  // namespace graspsim::runner
