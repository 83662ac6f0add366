// A plugin: the grasp generator "reach_first", which re-ranks the built-in generator's
// candidates, half by their own score and half by how near their TCP is to the robot's base (a
// short reach leaves the arm room to move). A scenario picks it with
//
//   perception: {grasp_generator: reach_first}
//
// and graspsim loads it with `graspsim run SCENARIO --plugin libreach_first.so` (or a program
// with graspsim::loadPlugin).
#include <graspsim/plugin.h>

#include <algorithm>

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

}  // namespace

GRASPSIM_PLUGIN(registry) {
  registry.addGraspGenerator("reach_first", [] { return std::make_unique<ReachFirst>(); });
}
