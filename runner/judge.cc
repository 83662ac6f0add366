#include "runner/judge.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/checks.h"

namespace graspsim::runner {
namespace {

// A tenth of a millimetre, or a hundredth below one millimetre (a tight slip limit and what broke it).
std::string mm(double m) {
  return std::abs(m) < 1e-3 ? fmt::format("{:.2f} mm", m * 1000) : fmt::format("{:.1f} mm", m * 1000);
}

std::string nameOf(const sim::World& world, int target) { return world.scene().instance().objects[target].name; }

FailureCause cause(FailureReason reason, std::string message) { return {reason, "", std::move(message)}; }

}  // namespace

std::optional<FailureCause> judgeClosed(const sim::World& world, int target) {
  constexpr double kClosedWidth = 0.002;  // m: below this the fingers met, whatever touches them
  const sim::PadContacts pads = sim::padContacts(world, target);
  if (pads.both() && world.gripperWidth() >= kClosedWidth) return std::nullopt;
  const char* which = pads.both()                 ? "the fingers closed completely on"
                      : !pads.left && !pads.right ? "neither pad touches"
                      : pads.left                 ? "the right pad does not touch"
                                                  : "the left pad does not touch";
  return cause(FailureReason::kPadsMissed, fmt::format("after closing, {} '{}' (width {})", which,
                                                       nameOf(world, target), mm(world.gripperWidth())));
}

std::optional<FailureCause> judgeHeld(const sim::World& world, int target, double max_slip, double max_slip_limit) {
  if (!sim::padContacts(world, target).both()) {
    return cause(FailureReason::kDropped, fmt::format("'{}' is no longer between both pads", nameOf(world, target)));
  }
  if (max_slip > max_slip_limit) {
    return cause(FailureReason::kSlipped, fmt::format("'{}' moved {} in the gripper (limit {})", nameOf(world, target),
                                                      mm(max_slip), mm(max_slip_limit)));
  }
  return std::nullopt;
}

std::optional<FailureCause> judgePick(const sim::World& world, int target, const scenario::SuccessSpec& success,
                                      double max_slip, double grasp_height, std::map<std::string, double>& metrics) {
  const double lift = world.objectPose(target).translation().z() - grasp_height;
  metrics["lift_height_m"] = lift;
  metrics["max_slip_m"] = max_slip;
  if (std::optional<FailureCause> f = judgeHeld(world, target, max_slip, success.max_slip)) return f;
  if (lift < success.min_lift) {
    return cause(FailureReason::kNotLifted,
                 fmt::format("'{}' held (slip {}) but lifted {} (at least {} required)", nameOf(world, target),
                             mm(max_slip), mm(lift), mm(success.min_lift)));
  }
  return std::nullopt;
}

std::optional<FailureCause> judgePlace(const sim::World& world, int target, const Eigen::Isometry3d& X_W_place,
                                       double tolerance, double max_tilt_deg, std::map<std::string, double>& metrics) {
  const Eigen::Isometry3d X_WO = world.objectPose(target);
  const double error = (X_WO.translation() - X_W_place.translation()).head<2>().norm();
  const double tilt = std::acos(std::clamp(X_WO.linear().col(2).z(), -1.0, 1.0)) * 180 / std::numbers::pi;
  metrics["place_error_m"] = error;
  metrics["place_tilt_deg"] = tilt;
  const std::string name = nameOf(world, target);
  const sim::PadContacts pads = sim::padContacts(world, target);
  if (pads.left || pads.right)
    return cause(FailureReason::kNotPlaced, fmt::format("'{}' still touches a pad after release", name));
  if (error > tolerance) {
    return cause(FailureReason::kNotPlaced,
                 fmt::format("'{}' is {} from the place pose (tolerance {})", name, mm(error), mm(tolerance)));
  }
  if (tilt > max_tilt_deg) {
    return cause(FailureReason::kNotPlaced,
                 fmt::format("'{}' is tilted {:.1f} deg (limit {:.1f})", name, tilt, max_tilt_deg));
  }
  return std::nullopt;
}

}  // namespace graspsim::runner
