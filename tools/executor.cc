#include "tools/executor.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "sim/checks.h"
#include "sim/mujoco_setup.h"

namespace graspsim::runner {

namespace {
std::string mm(double m) { return fmt::format("{:.1f} mm", m * 1000); }
}  // namespace

Executor::Executor(sim::World& world, sim::Controller& controller, const sim::Scenario& sc, int target,
                   EpisodeResult& result, Clock::time_point wall_start)
    : world_(world), controller_(controller), sc_(sc), target_(target), result_(result), wall_start_(wall_start) {}

bool Executor::follow(const sim::JointTrajectory& traj, const std::string& stage, double settle) {
  begin(stage);
  controller_.setTrajectory(traj, now());
  const double end = now() + traj.duration() + settle;
  while (now() < end) {
    if (!step()) return false;
  }
  if (holding()) {
    const sim::PadContacts pads = sim::padContacts(world_, target_);
    if (!pads.both()) return fail(EpisodeOutcome::kDropped, fmt::format("'{}' is no longer between both pads", targetName()));
    if (max_slip_ > sc_.success.max_slip) {
      return fail(EpisodeOutcome::kSlipped, fmt::format("'{}' moved {} in the gripper (limit {})", targetName(),
                                                        mm(max_slip_), mm(sc_.success.max_slip)));
    }
  }
  return finish(true, "");
}

// The scenario's object specs are not indexed like the instance's objects (counted copies).
std::string Executor::targetName() const { return world_.scene().instance().objects[target_].name; }

bool Executor::settleGripper(double max_s) {
  constexpr double kStillFor = 0.1, kStillSpeed = 1e-3;  // s, m/s
  const double dt = world_.model()->opt.timestep;
  double still = 0, prev = world_.gripperWidth();
  const double start = now();
  while (now() - start < max_s && still < kStillFor) {
    if (!step()) return false;
    const double w = world_.gripperWidth();
    still = std::abs(w - prev) / dt < kStillSpeed ? still + dt : 0.0;
    prev = w;
  }
  return true;
}

bool Executor::close(const std::string& stage) {
  begin(stage);
  controller_.setGripper(sim::GripperMode::kClose, sc_.gripper.grip_force);
  if (!settleGripper(1.5)) return false;
  result_.metrics["grip_width_m"] = world_.gripperWidth();
  const sim::PadContacts pads = sim::padContacts(world_, target_);
  if (!pads.both() || world_.gripperWidth() < 0.002) {
    const char* which = pads.both()                 ? "the fingers closed completely on"
                        : !pads.left && !pads.right ? "neither pad touches"
                        : pads.left                 ? "the right pad does not touch"
                                                    : "the left pad does not touch";
    return fail(EpisodeOutcome::kMissedGrasp,
                fmt::format("after closing, {} '{}' (width {})", which, targetName(), mm(world_.gripperWidth())));
  }
  // From here on the target is tracked relative to the TCP; slip counts from this grasp.
  X_TCP_O_ = world_.tcpPose().inverse() * world_.objectPose(target_);
  max_slip_ = 0.0;
  grasp_height_ = world_.objectPose(target_).translation().z();
  return finish(true, "");
}

bool Executor::open(const std::string& stage) {
  begin(stage);
  controller_.setGripper(sim::GripperMode::kOpen, sc_.gripper.open_force);
  X_TCP_O_.reset();
  if (!settleGripper(1.0)) return false;
  return finish(true, "");
}

bool Executor::hold(double seconds, const std::string& stage) {
  begin(stage);
  const double end = now() + seconds;
  const Eigen::Vector3d p_TCP_O = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
  double hold_slip = 0;
  while (now() < end) {
    if (!step()) return false;
    const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
    hold_slip = std::max(hold_slip, (p - p_TCP_O).norm());
  }
  result_.metrics["hold_slip_m"] = hold_slip;
  return finish(true, "");
}

bool Executor::checkPlaced(const Eigen::Isometry3d& X_W_place, double tolerance, double max_tilt_deg,
                           const std::string& stage) {
  begin(stage);
  const Eigen::Isometry3d X_WO = world_.objectPose(target_);
  const double error = (X_WO.translation() - X_W_place.translation()).head<2>().norm();
  const double tilt = std::acos(std::clamp(X_WO.linear().col(2).z(), -1.0, 1.0)) * 180 / M_PI;
  result_.metrics["place_error_m"] = error;
  result_.metrics["place_tilt_deg"] = tilt;
  const sim::PadContacts pads = sim::padContacts(world_, target_);
  if (pads.left || pads.right) {
    return fail(EpisodeOutcome::kPlaceFailed, fmt::format("'{}' still touches a pad after release", targetName()));
  }
  if (error > tolerance) {
    return fail(EpisodeOutcome::kPlaceFailed, fmt::format("'{}' is {} from the place pose (tolerance {})",
                                                          targetName(), mm(error), mm(tolerance)));
  }
  if (tilt > max_tilt_deg) {
    return fail(EpisodeOutcome::kPlaceFailed,
                fmt::format("'{}' is tilted {:.1f} deg (limit {:.1f})", targetName(), tilt, max_tilt_deg));
  }
  return finish(true, "");
}

void Executor::begin(const std::string& stage) {
  result_.stages.push_back({stage, true, now(), now(), ""});
  stage_clock_ = Clock::now();
}

bool Executor::finish(bool ok, const std::string& comment) {
  StageReport& s = result_.stages.back();
  s.ok = ok;
  s.end_s = now();
  s.comment = comment;
  control_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - stage_clock_).count();
  if (!ok) result_.message = s.name + ": " + comment;
  return ok;
}

bool Executor::fail(EpisodeOutcome outcome, const std::string& comment) {
  result_.outcome = outcome;
  return finish(false, comment);
}

bool Executor::step() {
  try {
    sim::controlStep(world_, controller_);
  } catch (const sim::MujocoError& e) {
    return fail(EpisodeOutcome::kDiverged, e.what());
  }
  if (const std::string fault = sim::simulationFault(world_); !fault.empty()) {
    return fail(EpisodeOutcome::kDiverged, "simulation diverged: " + fault);
  }
  const std::string contact = sim::unexpectedRobotContact(world_, target_);
  if (!contact.empty()) {
    return fail(EpisodeOutcome::kCollision, fmt::format("unplanned contact {} at t = {:.3f} s", contact, now()));
  }
  if (X_TCP_O_) {
    const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
    max_slip_ = std::max(max_slip_, (p - X_TCP_O_->translation()).norm());
  }
  if (now() > sc_.budgets.sim_time_s) {
    return fail(EpisodeOutcome::kTimeout, fmt::format("simulated time budget of {} s exceeded", sc_.budgets.sim_time_s));
  }
  // The wall clock is read every 100 steps: cheap, and precise enough for a budget.
  if (++steps_ % 100 == 0 && std::chrono::duration<double>(Clock::now() - wall_start_).count() > sc_.budgets.wall_time_s) {
    return fail(EpisodeOutcome::kTimeout, fmt::format("wall-clock budget of {} s exceeded", sc_.budgets.wall_time_s));
  }
  return true;
}

}  // namespace graspsim::runner
