// An object's friction decides whether a grasp holds: a can of mass m squeezed with F per finger
// can be carried by friction when 2 mu F exceeds its weight m g, and not otherwise. Real oracle
// picks (true pose, so that perception plays no part): the grasp, the lift and the hold are
// simulated at 1 kHz and judged from the world.
#include <gtest/gtest.h>

#include <cstdio>

#include "runner/run_episode.h"
#include "scenario/scenario.h"

namespace graspsim::runner {
namespace {

constexpr double kMass = 0.5, kGravity = 9.81;  // kg, m/s^2

struct Grip {
  double mu;     // the can's sliding friction
  double force;  // N per finger
};

EpisodeResult pick(const Grip& g, uint64_t seed) {
  scenario::Scenario s = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  scenario::ObjectSpec& can = s.objects[0];
  can.radius = common::Distribution::fixed(0.03);
  can.height = common::Distribution::fixed(0.12);
  can.mass = common::Distribution::fixed(kMass);
  can.friction = common::Distribution::fixed(g.mu);
  s.gripper.grip_force = g.force;
  return runEpisode(s, seed, {.capture = false, .world = WorldSource::kGroundTruth});
}

std::string describe(const Grip& g, const EpisodeResult& r) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "mu %.2f, F %.0f N (2 mu F = %.2f m g): ", g.mu, g.force,
                2 * g.mu * g.force / (kMass * kGravity));
  return buf + std::string(outcomeName(r.outcome())) + " " + r.message();
}

// 2 mu F >= 1.5 m g: friction carries the can with a margin.
TEST(FrictionTest, HoldsWhenFrictionCarriesTheWeight) {
  for (const Grip& g : {Grip{1.0, 5}, Grip{0.4, 10}, Grip{0.2, 20}}) {
    ASSERT_GE(2 * g.mu * g.force, 1.5 * kMass * kGravity);
    for (uint64_t seed : {1, 2}) {
      const EpisodeResult r = pick(g, seed);
      EXPECT_TRUE(r.success()) << describe(g, r);
    }
  }
}

// 2 mu F <= 0.5 m g: friction cannot carry the can. (Weaker still, the can slides out of the
// closing pads or into the palm: missed_grasp or collision, which is not what this tests.)
TEST(FrictionTest, SlipsOrDropsWhenFrictionCannotCarryTheWeight) {
  for (const Grip& g : {Grip{0.12, 10}, Grip{0.1, 10}, Grip{0.1, 12}}) {
    ASSERT_LE(2 * g.mu * g.force, 0.5 * kMass * kGravity);
    for (uint64_t seed : {1, 2}) {
      const EpisodeResult r = pick(g, seed);
      EXPECT_TRUE(r.outcome() == EpisodeOutcome::kSlipped || r.outcome() == EpisodeOutcome::kDropped) << describe(g, r);
      ASSERT_TRUE(r.failure.has_value());
      EXPECT_EQ(r.failure->layer(), FailureLayer::kPhysics);
    }
  }
}

}  // namespace
}  // namespace graspsim::runner
