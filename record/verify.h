// `graspsim replay DIR --verify`: simulates the recorded episode again from its scenario and
// seed and compares every recorded state, bit for bit, and every event (stages, trajectories,
// the result) as it comes; stops at the first difference and says what differs.
#pragma once

#include <string>

#include "record/recording.h"
#include "scenario/scenario.h"

namespace graspsim::record {

struct VerifyResult {
  bool identical = false;
  std::size_t steps_compared = 0, events_compared = 0;
  // The first difference: where (step and sim time, or the event) and what ("qpos[3]
  // 'elbow_joint': recorded 0.5 (0x3fe0000000000000), now ..."); empty when identical.
  std::string difference;
};

// `scenario` must be the recording's (the caller checks the hashes). Throws what runEpisode
// throws for input it cannot run.
VerifyResult verifyRecording(const Recording& recording, const scenario::Scenario& scenario);

}  // namespace graspsim::record
