// The one seed scheme: every random draw of an episode comes from a generator seeded with
// deriveSeed(episode_seed, stream, index), so that streams never share draws, a stream's draws do
// not depend on how many the others made, and the same (scenario, seed) gives the same episode
// in any process, on any worker, in any order.
//
//   std::mt19937_64 noise(deriveSeed(seed, SeedStream::kCameraNoise, capture));
#pragma once

#include <cstdint>

namespace graspsim::common {

// What a stream draws, and what its index counts.
enum class SeedStream : uint64_t {
  kSceneSample = 1,    // scenario::sample: counts, sizes, masses, frictions, poses, cameras; index 0
  // Depth noise of one capture; index: the episode's capture number (the first camera's). A
  // look that fuses cameras draws camera c > 0 from that seed derived again with index c.
  kCameraNoise = 2,
  kPerception = 3,     // RANSAC of one look at the scene; index: the look (attempt) number
  kTaskPlan = 4,       // one Task::plan (its stage context); index: the attempt number
  kMotionQuery = 5,    // one OMPL query; derived from its plan's seed; index: the query number
  kOmplGenerator = 6,  // the generators inside one OMPL query; derived from the query's seed;
                       // index: sampler, planner, simplifier
  kPlaceYaw = 7,       // the place yaw of a pick_place episode; index 0
  kPlanQueries = 8,    // `graspsim plan`: the random start/goal states; index 0
  // `graspsim plan`'s IK statistics: index 0 the random starts of the numeric IK, 1 the restarts
  // of the planner's IK.
  kPlanIkStarts = 9,
  // The restarts of numeric IK (planner::ArmIk) in one task plan; derived from its plan's seed
  // (StageContext); index 0.
  kIkRestarts = 10,
  // The seed an episode's grasp generator is handed (for its own randomness); index: the look
  // (attempt) number. A detector is handed kPerception's, which the built-in one's RANSAC draws from.
  kGraspGenerator = 11,
};

// SplitMix64's finaliser (Steele, Lea, Flood 2014): a bijection of 64-bit words whose outputs
// for consecutive inputs are statistically independent.
constexpr uint64_t splitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The seed of `stream`'s index-th generator in the episode (or query) seeded with `seed`: three
// chained SplitMix64 rounds, so that nearby seeds, streams and indices give unrelated seeds.
constexpr uint64_t deriveSeed(uint64_t seed, SeedStream stream, uint64_t index) {
  return splitMix64(splitMix64(splitMix64(seed) ^ static_cast<uint64_t>(stream)) ^ index);
}

}  // namespace graspsim::common
