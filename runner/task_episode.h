// The perception-in-the-loop episode: capture -> perceive -> planning scene from what was
// detected -> the scenario's task as a stage tree -> plan -> execute the best solution segment
// by segment with physical checks -> on an execution failure capture, perceive and plan again
// (task.retries times). The planner never sees the simulator's ground truth; the truth only
// scores perception and judges the outcome.
#pragma once

#include <cstdint>

#include "sim/scenario.h"
#include "runner/episode.h"

namespace graspsim::runner {

// Bad input found while building the task (a custom stage the simulated robot cannot do)
// throws TaskBuildError (tools/task_builder.h); sampling and compiling throw as for the oracle.
EpisodeResult runTaskEpisode(const sim::Scenario& scenario, uint64_t seed, const EpisodeOptions& options = {});

}  // namespace graspsim::runner
