#include "runner/executor.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "runner/judge.h"
#include "sim/checks.h"
#include "sim/mujoco_setup.h"

namespace graspsim::runner {

Executor::Executor(sim::World& world, sim::Controller& controller, const scenario::Scenario& sc, int target,
                   Clock::time_point wall_start, EpisodeObserver* observer)
    : world_(world),
      controller_(controller),
      sc_(sc),
      target_(target),
      observer_(observer),
      overload_(world.scene()),
      wall_start_(wall_start) {}

SegmentResult Executor::follow(const sim::JointTrajectory& traj, const std::string& stage, double settle) {
  begin(stage);
  controller_.setTrajectory(traj, now());
  if (observer_) observer_->planned(stage, traj, now());
  const double end = now() + traj.duration() + settle;
  while (now() < end) {
    if (SegmentResult f = step()) return f;
  }
  if (holding()) {
    if (std::optional<FailureCause> f = judgeHeld(world_, target_, max_slip_, sc_.success.max_slip)) {
      f->stage = stage;
      return finish(std::move(f));
    }
  }
  return finish(std::nullopt);
}

// The scenario's object specs are not indexed like the instance's objects (counted copies).
std::string Executor::targetName() const { return world_.scene().instance().objects[target_].name; }

std::string Executor::load() const {
  if (!holding()) return "the gripper holds nothing";
  const double mass = world_.model()->body_mass[world_.scene().ids().object_body[target_]];
  return fmt::format("the gripper holds '{}' of {:.2f} kg ({:.1f} N)", targetName(), mass,
                     mass * -world_.model()->opt.gravity[2]);
}

SegmentResult Executor::settleGripper(double max_s) {
  constexpr double kStillFor = 0.1, kStillSpeed = 1e-3;  // s, m/s
  const double dt = world_.model()->opt.timestep;
  double still = 0, prev = world_.gripperWidth();
  const double start = now();
  while (now() - start < max_s && still < kStillFor) {
    if (SegmentResult f = step()) return f;
    const double w = world_.gripperWidth();
    still = std::abs(w - prev) / dt < kStillSpeed ? still + dt : 0.0;
    prev = w;
  }
  return std::nullopt;
}

SegmentResult Executor::close(const std::string& stage) {
  begin(stage);
  controller_.setGripper(sim::GripperMode::kClose, sc_.gripper.grip_force);
  if (SegmentResult f = settleGripper(1.5)) return f;
  metrics_["grip_width_m"] = world_.gripperWidth();
  if (std::optional<FailureCause> f = judgeClosed(world_, target_)) {
    f->stage = stage;
    return finish(std::move(f));
  }
  // From here on the target is tracked relative to the TCP; slip counts from this grasp.
  X_TO_ = world_.tcpPose().inverse() * world_.objectPose(target_);
  max_slip_ = 0.0;
  grasp_height_ = world_.objectPose(target_).translation().z();
  return finish(std::nullopt);
}

SegmentResult Executor::open(const std::string& stage) {
  begin(stage);
  controller_.setGripper(sim::GripperMode::kOpen, sc_.gripper.open_force);
  X_TO_.reset();
  if (SegmentResult f = settleGripper(1.0)) return f;
  return finish(std::nullopt);
}

SegmentResult Executor::holdAndJudge(double seconds, const std::string& stage) {
  begin(stage);
  const double end = now() + seconds;
  const Eigen::Vector3d p_TCP_O = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
  double hold_slip = 0;
  while (now() < end) {
    if (SegmentResult f = step()) return f;
    const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
    hold_slip = std::max(hold_slip, (p - p_TCP_O).norm());
  }
  metrics_["hold_slip_m"] = hold_slip;
  std::optional<FailureCause> f = judgePick(world_, target_, sc_.success, max_slip_, grasp_height_, metrics_);
  if (f) f->stage = stage;
  return finish(std::move(f));
}

SegmentResult Executor::checkPlaced(const Eigen::Isometry3d& X_W_place, double tolerance, double max_tilt_deg,
                                    const std::string& stage) {
  begin(stage);
  std::optional<FailureCause> f = judgePlace(world_, target_, X_W_place, tolerance, max_tilt_deg, metrics_);
  if (f) f->stage = stage;
  return finish(std::move(f));
}

void Executor::begin(const std::string& stage) {
  stages_.push_back({stage, true, now(), now(), ""});
  stage_clock_ = Clock::now();
  if (observer_) observer_->stageBegan(stage, now());
}

SegmentResult Executor::finish(SegmentResult failure) {
  if (failure && holding()) {  // the figures of the failure's story, whatever the stage
    metrics_["max_slip_m"] = max_slip_;
    metrics_["lift_height_m"] = world_.objectPose(target_).translation().z() - grasp_height_;
  }
  ExecutedStage& s = stages_.back();
  s.ok = !failure;
  s.end_s = now();
  s.comment = failure ? failure->message : "";
  control_ms_ += std::chrono::duration<double, std::milli>(Clock::now() - stage_clock_).count();
  if (observer_) observer_->stageEnded(s);
  return failure;
}

SegmentResult Executor::fail(FailureReason reason, const std::string& message) {
  return finish(FailureCause{reason, stages_.back().name, message});
}

SegmentResult Executor::step() {
  ++steps_;
  const double step_end = now() + world_.model()->opt.timestep;
  try {
    sim::controlStep(world_, controller_, steps_ == nan_step_);
  } catch (const sim::MujocoError& e) {
    diverged_at_ = step_end;
    return fail(FailureReason::kDiverged, e.what());
  }
  if (observer_) observer_->stepped(world_, steps_);
  if (const std::string fault = sim::simulationFault(world_); !fault.empty()) {
    diverged_at_ = step_end;
    return fail(FailureReason::kDiverged, fmt::format("simulation diverged in control step {}: {}", steps_, fault));
  }
  const std::string contact = sim::unexpectedRobotContact(world_, target_);
  if (!contact.empty()) {
    return fail(FailureReason::kUnplannedContact, fmt::format("unplanned contact {} at t = {:.3f} s", contact, now()));
  }
  if (const std::optional<OverloadWatch::Overload> o = overload_.check(world_, controller_, now())) {
    metrics_["overload_torque_nm"] = o->torque;
    metrics_["overload_limit_nm"] = o->limit;
    metrics_["tcp_lag_m"] = o->lag;
    return fail(FailureReason::kOverloaded, o->describe(load()));
  }
  if (X_TO_) {
    const Eigen::Vector3d p = (world_.tcpPose().inverse() * world_.objectPose(target_)).translation();
    max_slip_ = std::max(max_slip_, (p - X_TO_->translation()).norm());
  }
  if (now() > sc_.budgets.sim_time_s) {
    return fail(FailureReason::kSimTimeBudget,
                fmt::format("simulated time budget of {} s exceeded", sc_.budgets.sim_time_s));
  }
  // The wall clock is read every 100 steps: cheap, and precise enough for a budget.
  if (steps_ % 100 == 0 &&
      std::chrono::duration<double>(Clock::now() - wall_start_).count() > sc_.budgets.wall_time_s) {
    return fail(FailureReason::kWallTimeBudget,
                fmt::format("wall-clock budget of {} s exceeded", sc_.budgets.wall_time_s));
  }
  return std::nullopt;
}

void finishEpisode(const Executor& exec, const sim::World& world, Executor::Clock::time_point wall_start,
                   EpisodeResult& result) {
  result.stages.insert(result.stages.end(), exec.stages().begin(), exec.stages().end());
  result.sim_time_s = exec.now();
  result.timings_ms["control"] = exec.controlMs();
  result.final_qpos.assign(world.data()->qpos, world.data()->qpos + world.model()->nq);
  result.wall_time_s = std::chrono::duration<double>(Executor::Clock::now() - wall_start).count();
  result.timings_ms["total"] = result.wall_time_s * 1000;
}

}  // namespace graspsim::runner
