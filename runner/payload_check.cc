#include "runner/payload_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "planner/arm_ik.h"
#include "planner/kinematics.h"
#include "planner/robot_model.h"
#include "scenario/sample.h"
#include "sim/scene.h"

namespace graspsim::runner {
namespace {

constexpr int kDensityDraws = 32;

// The heaviest the target can be drawn.
double heaviest(const scenario::Scenario& sc, const scenario::ObjectSpec& spec) {
  if (!spec.density) return spec.mass.hi();
  double mass = 0;
  for (uint64_t seed = 0; seed < kDensityDraws; ++seed) {
    const scenario::SceneInstance draw = scenario::sample(sc, seed);
    mass = std::max(mass, draw.objects[draw.targetIndex()].mass);
  }
  return mass;
}

struct Holding {
  int joint = -1;  // the joint nearest (or furthest beyond) its limit, relative to the limit
  double torque = 0, limit = 0, ratio = 0;
};

// The torques that hold the arm still at q with `mass` at the TCP, against the actuators' limits.
Holding holding(sim::World& world, const planner::RobotModel& robot, const sim::ArmVector& limits,
                const sim::ArmVector& q, double mass) {
  world.setArmQ(q);
  world.forward();
  const sim::SceneIds& ids = world.scene().ids();
  const planner::Jacobian J = planner::tcpJacobian(robot, q);
  const Eigen::Vector3d load(0, 0, mass * -world.model()->opt.gravity[2]);
  Holding worst;
  for (int i = 0; i < robot.dof(); ++i) {
    const double tau = world.data()->qfrc_bias[ids.arm_dof[i]] + J.col(i).head<3>().dot(load);
    const double ratio = std::abs(tau) / limits[i];
    if (ratio > worst.ratio) worst = {i, tau, limits[i], ratio};
  }
  return worst;
}

}  // namespace

std::vector<std::string> payloadWarnings(const scenario::Scenario& sc) {
  const auto spec = std::find_if(sc.objects.begin(), sc.objects.end(),
                                 [&](const scenario::ObjectSpec& o) { return o.name == sc.task.target; });
  if (spec == sc.objects.end()) return {};
  const double mass = heaviest(sc, *spec);
  const scenario::SceneInstance instance = scenario::sample(sc, sc.seed);
  const std::shared_ptr<const sim::Scene> scene = sim::Scene::compile(instance);
  sim::World world(scene);
  const planner::RobotModel robot = planner::RobotModel::fromMujoco(*scene);
  const sim::ArmVector home = world.armQ();
  const planner::ArmIk ik(robot, 0);
  const sim::ArmVector limits = scene->armTorqueLimits();

  // The far corner of the target's position range from the base.
  const Eigen::Vector3d base = scenario::basePose(sc.robot).translation();
  Eigen::Vector2d far(spec->xy[0].lo(), spec->xy[1].lo());
  for (const double x : {spec->xy[0].lo(), spec->xy[0].hi()})
    for (const double y : {spec->xy[1].lo(), spec->xy[1].hi()})
      if ((Eigen::Vector2d(x, y) - base.head<2>()).norm() > (far - base.head<2>()).norm()) far = {x, y};
  const double centre = instance.objects[instance.targetIndex()].height / 2;
  const Eigen::Vector3d p_WT(far.x(), far.y(), sc.table.height + centre + sc.task.lift);
  // The TCP pointing down (a top grasp), and pointing away from the base (a side grasp, the
  // built-in generator's choice for an upright cylinder): the load's lever differs at the wrist.
  const Eigen::Vector2d out = (far - base.head<2>()).normalized();
  const Eigen::Vector3d z_side(out.x(), out.y(), 0), y_side(-out.y(), out.x(), 0);
  struct Grasp {
    const char* name;
    Eigen::Matrix3d R_WT;
  };
  Grasp grasps[2] = {{"a top grasp", Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix()}, {"a side grasp", {}}};
  grasps[1].R_WT << y_side.cross(z_side), y_side, z_side;
  std::optional<Holding> worst;  // over the grasps, of each one's best IK solution
  const char* worst_grasp = "";
  for (const Grasp& g : grasps) {
    Eigen::Isometry3d X_WT = Eigen::Isometry3d::Identity();
    X_WT.linear() = g.R_WT;
    X_WT.translation() = p_WT;
    const planner::IkSolutions solutions = ik.solveTcp(X_WT, home);
    std::optional<Holding> best;
    for (int k = 0; k < solutions.count; ++k) {
      const Holding h = holding(world, robot, limits, solutions.q[k], mass);
      if (!best || h.ratio < best->ratio) best = h;
    }
    if (best && (!worst || best->ratio > worst->ratio)) {
      worst = best;
      worst_grasp = g.name;
    }
  }
  if (!worst || worst->ratio <= 1.0) return {};  // out of reach (ik_failed tells), or holdable
  const common::SourceLoc& loc = spec->density ? spec->density->loc : spec->mass.loc;
  const std::string at = loc.file.empty() ? spec->loc.str() : loc.str();
  const double reach = (far - base.head<2>()).norm();
  return {fmt::format(
      "{}: warning: target '{}' of up to {:.2f} kg, held in {} {:.2f} m from the robot's base (the far corner of "
      "its position range) and {:.2f} m up, needs {:.1f} N*m at joint '{}' (limit {:.1f} N*m) in the arm's best "
      "configuration for it: beyond the arm's payload there, such episodes end overloaded",
      at, spec->name, mass, worst_grasp, reach, sc.task.lift, std::abs(worst->torque), robot.joints[worst->joint].name,
      worst->limit)};
}

}  // namespace graspsim::runner
