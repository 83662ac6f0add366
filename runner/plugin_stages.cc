#include "runner/plugin_stages.h"

#include <fmt/format.h>
#include <graspsim/registry.h>
#include <graspsim/stage.h>

#include <cmath>
#include <stdexcept>
#include <utility>

#include "common/seeds.h"
#include "planner/kinematics.h"
#include "planner/motion_planner.h"
#include "planner/valid_ik.h"
#include "runner/extensions.h"
#include "scenario/stage_catalogue.h"

namespace graspsim::runner {

namespace {

namespace st = planner::stages;
namespace task = planner::task;

constexpr FailureReason kReason = FailureReason::kStageError;
constexpr double kPointMotion = 0.005;  // m: how finely a proposed motion is checked for collisions
constexpr double kSameJoint = 1e-6;     // rad: a connecting motion ends at the next start

std::vector<double> toStd(const sim::ArmVector& q) { return {q.data(), q.data() + q.size()}; }

// Why `q` is not an arm configuration (a plugin's bug); empty when it is one.
std::string malformedQ(const std::vector<double>& q, int dof) {
  if (static_cast<int>(q.size()) != dof) return fmt::format("{} values for an arm of {} joints", q.size(), dof);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (!std::isfinite(q[i])) return fmt::format("joint {} is {}", i + 1, q[i]);
  }
  return "";
}

sim::ArmVector toArm(const std::vector<double>& q, int dof) {
  if (std::string why = malformedQ(q, dof); !why.empty()) throw std::invalid_argument("a configuration of " + why);
  return Eigen::Map<const sim::ArmVector>(q.data(), static_cast<Eigen::Index>(q.size()));
}

// Why `q` is outside the joint limits; empty when inside.
std::string outsideLimits(const planner::RobotModel& robot, const sim::ArmVector& q) {
  for (int i = 0; i < robot.dof(); ++i) {
    if (q[i] < robot.lower_limits[i] || q[i] > robot.upper_limits[i]) {
      return fmt::format("joint {} at {:.3f} rad is outside its limits [{:.3f}, {:.3f}]", i + 1, q[i],
                         robot.lower_limits[i], robot.upper_limits[i]);
    }
  }
  return "";
}

StageState publicState(const st::StageContext& ctx, const st::RobotState& s) {
  return {toStd(s.q), planner::tcpPose(ctx.robot, s.q), s.scene.attached().has_value()};
}

// The planning robot and the scene of one state, for the calls of a plugin's stage.
class Tools : public StageTools {
 public:
  Tools(st::StageContext& ctx, const st::RobotState& state, const std::vector<double>& home)
      : ctx_(&ctx), state_(state), home_(home) {}

  std::size_t dof() const override { return static_cast<std::size_t>(ctx_->robot.dof()); }
  std::vector<double> lowerLimits() const override { return toStd(ctx_->robot.lower_limits); }
  std::vector<double> upperLimits() const override { return toStd(ctx_->robot.upper_limits); }
  std::vector<double> home() const override { return home_; }
  Eigen::Isometry3d tcpPose(const std::vector<double>& q) const override {
    return planner::tcpPose(ctx_->robot, toArm(q, ctx_->robot.dof()));
  }
  std::vector<std::vector<double>> ik(const Eigen::Isometry3d& X_WT, const std::vector<double>& near) const override {
    const planner::ValidIkResult r =
        planner::validIkSolutions(ctx_->ik, *state_.checker, X_WT, toArm(near, ctx_->robot.dof()));
    std::vector<std::vector<double>> out;
    for (const sim::ArmVector& q : r.solutions) out.push_back(toStd(q));
    return out;
  }
  bool collisionFree(const std::vector<double>& q) const override {
    return state_.checker->isValid(toArm(q, ctx_->robot.dof()));
  }
  std::vector<std::vector<double>> planPath(const std::vector<double>& from, const std::vector<double>& to,
                                            double budget_s) const override {
    if (!(budget_s > 0 && budget_s <= 60)) throw std::invalid_argument(fmt::format("planPath: a budget of {} s", budget_s));
    planner::PlannerOptions options;
    options.time_budget_s = budget_s;
    options.seed = common::deriveSeed(ctx_->seed, common::SeedStream::kMotionQuery, ++ctx_->queries);
    const planner::PlanResult r = planner::MotionPlanner(*state_.checker)
                                      .plan(toArm(from, ctx_->robot.dof()), toArm(to, ctx_->robot.dof()), options);
    std::vector<std::vector<double>> out;
    for (const sim::ArmVector& q : r.path) out.push_back(toStd(q));
    return r.ok() ? out : std::vector<std::vector<double>>{};
  }
  Eigen::Isometry3d targetPose() const override { return state_.scene.objectPose(ctx_->target); }

 private:
  st::StageContext* ctx_;
  const st::RobotState& state_;
  const std::vector<double>& home_;
};

// What the adapters share: the plugin's stage, who it is, the fault slot and the checks.
template <class Public>
class Adapter {
 public:
  Adapter(std::unique_ptr<Public> stage, std::string name, ExtensionIdentity who, st::StageContext& ctx,
          std::vector<double> home, PluginStageFault& fault)
      : stage_(std::move(stage)), name_(std::move(name)), who_(std::move(who)), ctx_(ctx), home_(std::move(home)),
        fault_(fault) {}

 protected:
  // A call into the plugin: a throw is recorded as the plan's fault, then fails the stage's call.
  template <class Call>
  auto call(Call&& c) {
    try {
      return guarded(who_, kReason, std::forward<Call>(c));
    } catch (const PluginFailure& e) {
      record(e.what());
      throw;
    }
  }
  // A malformed answer: the plan's fault, and a failure of the stage.
  task::SubTrajectory faulted(const std::string& why) {
    std::string message = who_.text + " answered " + why;
    record(message);
    return task::SubTrajectory::failure(std::move(message));
  }
  void record(const std::string& message) {
    if (fault_.message) return;  // the first is the cause
    fault_.message = message;
    fault_.stage = name_;
  }

  // `m` from `from` checked and timed; `to`: where a connecting motion must end.
  task::SubTrajectory motion(const st::RobotState& from, const StageMotion& m, const st::RobotState* to = nullptr) {
    if (m.failed) return task::SubTrajectory::failure(m.comment);
    const int dof = ctx_.robot.dof();
    if (m.waypoints.empty()) return faulted("a motion without waypoints");
    for (std::size_t i = 0; i < m.waypoints.size(); ++i) {
      if (std::string why = malformedQ(m.waypoints[i], dof); !why.empty()) {
        return faulted(fmt::format("a motion whose waypoint {} has {}", i + 1, why));
      }
    }
    if (!(m.speed > 0 && m.speed <= 1)) return faulted(fmt::format("a motion at speed {}, not in (0, 1]", m.speed));
    if (!(std::isfinite(m.cost) && m.cost >= 0)) return faulted(fmt::format("a motion of cost {}", m.cost));
    st::Segment segment;
    segment.kind = st::Segment::Kind::kArm;
    segment.path.push_back(from.q);
    for (const std::vector<double>& w : m.waypoints) segment.path.push_back(toArm(w, dof));
    if (to != nullptr && (segment.path.back() - to->q).cwiseAbs().maxCoeff() > kSameJoint) {
      return faulted("a connecting motion that does not end where the next stage starts");
    }
    for (std::size_t i = 1; i < segment.path.size(); ++i) {
      if (std::string why = outsideLimits(ctx_.robot, segment.path[i]); !why.empty()) {
        return task::SubTrajectory::failure(fmt::format("waypoint {}: {}", i, why));
      }
    }
    std::string why;
    if (!planner::MotionPlanner(*from.checker).pathIsValid(segment.path, kPointMotion, &why)) {
      return task::SubTrajectory::failure("the motion is not collision-free: " + why);
    }
    task::SubTrajectory out;
    out.end = st::withQ(from, segment.path.back());
    out.cost = ctx_.motionCost(segment.path, m.speed, segment.trajectory) + m.cost;
    out.comment = m.comment;
    out.trajectory = std::move(segment);
    return out;
  }

  Tools tools(const st::RobotState& s) const { return Tools(ctx_, s, home_); }

  std::unique_ptr<Public> stage_;
  std::string name_;
  ExtensionIdentity who_;
  st::StageContext& ctx_;
  std::vector<double> home_;
  PluginStageFault& fault_;
};

class PluginGenerator : public task::Generator, Adapter<GeneratorStage> {
 public:
  PluginGenerator(const std::string& name, Adapter<GeneratorStage> adapter, task::InterfaceState current)
      : Generator(name), Adapter(std::move(adapter)), current_(std::move(current)) {}

 protected:
  void restart() override {
    called_ = false;
    pending_.clear();
  }
  std::optional<task::SubTrajectory> spawn() override {
    const st::RobotState& now = st::robotState(current_);
    if (!called_) {
      called_ = true;
      pending_ = call([&] { return stage_->spawn(tools(now)); });
      next_ = 0;
    }
    if (next_ >= pending_.size()) return std::nullopt;
    const std::size_t index = next_++;
    const SpawnedState& state = pending_[index];
    if (state.failed) return task::SubTrajectory::failure(state.comment);
    if (std::string why = malformedQ(state.q, ctx_.robot.dof()); !why.empty()) {
      return faulted(fmt::format("spawned state {} of {}", index + 1, why));
    }
    if (!(std::isfinite(state.cost) && state.cost >= 0)) {
      return faulted(fmt::format("spawned state {} of cost {}", index + 1, state.cost));
    }
    const sim::ArmVector q = toArm(state.q, ctx_.robot.dof());
    std::string why = outsideLimits(ctx_.robot, q);
    if (why.empty() && !now.checker->isValid(q, &why)) why = "in collision: " + why;
    if (!why.empty()) return task::SubTrajectory::failure(fmt::format("spawned state {}: {}", index + 1, why));
    task::SubTrajectory out;
    out.end = st::withQ(now, q);
    out.cost = state.cost;
    out.comment = state.comment;
    out.trajectory = st::Segment{};
    return out;
  }

 private:
  task::InterfaceState current_;
  bool called_ = false;
  std::vector<SpawnedState> pending_;
  std::size_t next_ = 0;
};

class PluginPropagator : public task::PropagatingForward, Adapter<PropagatingStage> {
 public:
  PluginPropagator(const std::string& name, Adapter<PropagatingStage> adapter)
      : PropagatingForward(name), Adapter(std::move(adapter)) {}

 protected:
  std::vector<task::SubTrajectory> propagate(const task::InterfaceState& start) override {
    const st::RobotState& s = st::robotState(start);
    const std::vector<StageMotion> motions = call([&] { return stage_->propagate(publicState(ctx_, s), tools(s)); });
    std::vector<task::SubTrajectory> out;
    for (const StageMotion& m : motions) out.push_back(motion(s, m));
    return out;
  }
};

class PluginConnector : public task::Connecting, Adapter<ConnectingStage> {
 public:
  PluginConnector(const std::string& name, Adapter<ConnectingStage> adapter)
      : Connecting(name), Adapter(std::move(adapter)) {}

 protected:
  task::SubTrajectory connect(const task::InterfaceState& from, const task::InterfaceState& to) override {
    const st::RobotState& a = st::robotState(from);
    const st::RobotState& b = st::robotState(to);
    const StageMotion m = call([&] { return stage_->connect(publicState(ctx_, a), publicState(ctx_, b), tools(a)); });
    return motion(a, m, &b);
  }
  bool compatible(const task::InterfaceState& from, const task::InterfaceState& to) const override {
    return st::sameHold(st::robotState(from), st::robotState(to));
  }
};

// The properties the plugin declared, as the parser validated them.
StageProperties propertiesOf(const scenario::StageSpec& spec) {
  std::map<std::string, StageProperties::Value> values;
  for (const auto& [key, property] : spec.properties) {
    if (const auto* d = std::get_if<double>(&property.value)) values.emplace(key, *d);
    if (const auto* t = std::get_if<std::string>(&property.value)) values.emplace(key, *t);
    if (const auto* v = std::get_if<std::vector<double>>(&property.value)) values.emplace(key, *v);
  }
  for (const scenario::PropRule& common : scenario::commonStageProps()) values.erase(std::string(common.key));
  return StageProperties(std::move(values));
}

template <class Public>
std::unique_ptr<Public> as(std::unique_ptr<Stage> made) {
  return std::unique_ptr<Public>(static_cast<Public*>(made.release()));  // makeStage checked the role
}

}  // namespace

std::unique_ptr<task::Stage> makePluginStage(const scenario::StageSpec& spec, st::StageContext& ctx,
                                             const task::InterfaceState& current, std::vector<double> home,
                                             PluginStageFault& fault) {
  ExtensionIdentity who = ExtensionIdentity::registered(ExtensionKind::kStage, spec.plugin_type);
  who.text = "stage '" + spec.name + "': " + who.text;
  std::unique_ptr<Stage> made =
      guarded(who, kReason, [&] { return registry().makeStage(spec.plugin_type, propertiesOf(spec)); });
  switch (made->role()) {
    case StageRole::kGenerator:
      return std::make_unique<PluginGenerator>(
          spec.name, Adapter<GeneratorStage>(as<GeneratorStage>(std::move(made)), spec.name, who, ctx, std::move(home), fault),
          current);
    case StageRole::kPropagating:
      return std::make_unique<PluginPropagator>(
          spec.name, Adapter<PropagatingStage>(as<PropagatingStage>(std::move(made)), spec.name, who, ctx, std::move(home), fault));
    case StageRole::kConnecting:
      return std::make_unique<PluginConnector>(
          spec.name, Adapter<ConnectingStage>(as<ConnectingStage>(std::move(made)), spec.name, who, ctx, std::move(home), fault));
  }
  throw PluginFailure(kReason, who.text + " made a stage of an unknown role");
}

}  // namespace graspsim::runner
