// The one judge of an episode's physical verdicts, read off the simulated world (never off the
// plan): whether the pads closed on the target, whether it is still held, whether the pick
// succeeded after the hold, and whether a place put it down where asked. Each returns the
// failure, or nullopt when the check passes; the caller names the stage.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "runner/episode.h"
#include "sim/scene.h"

namespace graspsim::runner {

// After closing: both pads touch the target and the fingers did not close completely
// (pads_missed otherwise).
std::optional<FailureCause> judgeClosed(const sim::World& world, int target);

// While held: the target is between both pads (dropped) and has moved at most max_slip_limit in
// the gripper since the grasp (slipped); `max_slip` is the largest motion measured so far.
std::optional<FailureCause> judgeHeld(const sim::World& world, int target, double max_slip, double max_slip_limit);

// The pick, after the hold: held as above, and risen at least success.min_lift above the height
// at which it was grasped (not_lifted otherwise). Writes lift_height_m and max_slip_m.
std::optional<FailureCause> judgePick(const sim::World& world, int target, const scenario::SuccessSpec& success,
                                      double max_slip, double grasp_height, std::map<std::string, double>& metrics);

// After a release: no pad touches the target, its base centre is within `tolerance` of
// X_W_place in the table plane and its axis within max_tilt_deg of vertical (not_placed
// otherwise). Writes place_error_m and place_tilt_deg.
std::optional<FailureCause> judgePlace(const sim::World& world, int target, const Eigen::Isometry3d& X_W_place,
                                       double tolerance, double max_tilt_deg, std::map<std::string, double>& metrics);

}  // namespace graspsim::runner
