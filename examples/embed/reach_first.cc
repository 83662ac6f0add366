// A plugin: the grasp generator "reach_first", which re-ranks the built-in generator's
// candidates, half by their own score and half by how near their TCP is to the robot's base (a
// short reach leaves the arm room to move), and the stage type "wrist_shake", which turns the
// wrist back and forth (after the lift, a loose grasp shows before the hold), and the episode
// observer "tcp_speed", whose metrics land in result.json under plugins.tcp_speed. A scenario
// picks them with
//
//   perception: {grasp_generator: reach_first}
//   task: {type: custom, stages: [..., {type: wrist_shake, angle: 0.5}]}
//   observers: [tcp_speed]
//
// and graspsim loads it with `graspsim run SCENARIO --plugin libreach_first.so` (or a program
// with graspsim::loadPlugin).
#include <graspsim/plugin.h>

#include <algorithm>
#include <map>

namespace {

class ReachFirst : public graspsim::GraspGenerator {
 public:
  // One instance per episode: the wrapped generator is the episode's too.
  ReachFirst() : builtin_(graspsim::registry().makeGraspGenerator("builtin")) {}

  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest& request) override {
    constexpr double kFarReach = 1.0;  // m from the base in the table plane: no reach bonus
    std::vector<graspsim::GraspCandidate> candidates = builtin_->generate(request);
    for (const std::string& n : builtin_->notes()) note(n);
    for (graspsim::GraspCandidate& g : candidates) {
      const double reach = (g.pose.translation() - request.robot_base.translation()).head<2>().norm();
      g.score = 0.5 * g.score + 0.5 * std::clamp(1.0 - reach / kFarReach, 0.0, 1.0);
    }
    note("reach_first re-ranked " + std::to_string(candidates.size()) + " candidates");
    return candidates;  // graspsim sorts them by score
  }

 private:
  std::unique_ptr<graspsim::GraspGenerator> builtin_;
};

// Turns the last joint by `angle` and back, `times` times, at a third of the joint limits.
// graspsim checks the motion (limits, collisions) and the physical checks follow it.
class WristShake : public graspsim::PropagatingStage {
 public:
  WristShake(double angle, int times) : angle_(angle), times_(times) {}

  std::vector<graspsim::StageMotion> propagate(const graspsim::StageState& start,
                                               const graspsim::StageTools& tools) override {
    std::vector<double> turned = start.q;
    turned.back() += angle_;
    if (turned.back() > tools.upperLimits().back()) turned.back() = start.q.back() - angle_;  // the other way
    graspsim::StageMotion m;
    for (int i = 0; i < times_; ++i) {
      m.waypoints.push_back(turned);
      m.waypoints.push_back(start.q);
    }
    m.speed = 0.3;
    m.comment = "wrist shaken " + std::to_string(times_) + " times";
    return {m};
  }

 private:
  double angle_;
  int times_;
};

// The TCP's top speed and the time it spent faster than 0.25 m/s, looked at every 10 ms.
class TcpSpeed : public graspsim::Observer {
 public:
  void started(const graspsim::WorldView& world) override { last_ = world; }
  void stepped(const graspsim::WorldView& world) override {
    const double dt = world.time - last_.time;
    const double speed = (world.tcp.translation() - last_.tcp.translation()).norm() / dt;
    top_ = std::max(top_, speed);
    if (speed > 0.25) fast_s_ += dt;
    last_ = world;
  }
  std::map<std::string, double> metrics() const override {
    return {{"top_speed_mps", top_}, {"fast_s", fast_s_}};
  }

 private:
  graspsim::WorldView last_;
  double top_ = 0.0, fast_s_ = 0.0;
};

}  // namespace

GRASPSIM_PLUGIN(registry) {
  registry.addObserver("tcp_speed", [] { return std::make_unique<TcpSpeed>(); });
  registry.addGraspGenerator("reach_first", [] { return std::make_unique<ReachFirst>(); });
  using Rule = graspsim::StagePropertyRule;
  registry.addStage("wrist_shake",
                    {.role = graspsim::StageRole::kPropagating,
                     .properties = {{.key = "angle", .min = 0.0, .max = 1.5, .required = true},
                                    {.key = "times", .kind = Rule::Kind::kInteger, .min = 1, .max = 5}}},
                    [](const graspsim::StageProperties& p) {
                      return std::make_unique<WristShake>(p.number("angle", 0.0), static_cast<int>(p.number("times", 1)));
                    });
}
