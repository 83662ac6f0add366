// runEpisode, the one entry point of an episode (runner/episode.h holds what it gives back).
#pragma once

#include <cstdint>

#include "runner/episode.h"
#include "scenario/scenario.h"

namespace graspsim::runner {

// The one episode: sample the scenario with `seed`, compile the scene, look (render the first
// camera, perceive; or read the truth), build the planning scene and the scenario's task as a
// stage tree, plan, execute the best solution at 1 kHz segment by segment with the judge after
// each, and on a failed grasp back off, look and plan again (task.retries). Reentrant: no
// globals, no static mutable state; episodes may run in parallel threads.
//
// Bad input found while building the task (a custom stage the simulated robot cannot do) throws
// TaskBuildError (runner/task_builder.h); a scene that cannot be sampled or compiled throws
// scenario::SampleError or sim::SceneError; a scenario without a camera std::invalid_argument.
EpisodeResult runEpisode(const scenario::Scenario& scenario, uint64_t seed, const EpisodeOptions& options = {});

}  // namespace graspsim::runner
