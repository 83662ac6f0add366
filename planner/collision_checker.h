// Arm-configuration validity through MuJoCo collision detection on planner-owned data.
// Thread-safe: each call borrows an mjData from a pool, so any number of threads may check
// concurrently against the same (immutable) planning scene.
#pragma once

#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace graspsim::planner {

using sim::ArmVector;

// What the motion planner asks of a configuration; CollisionChecker is the real one, tests use
// stand-ins. Implementations must be thread-safe.
class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  virtual bool isValid(const ArmVector& q, int allowed_object = -1, std::string* why = nullptr) const = 0;
};

class CollisionChecker : public ValidityChecker {
 public:
  explicit CollisionChecker(std::shared_ptr<const sim::Scene> planning_scene);
  ~CollisionChecker() override;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when q is within the joint limits and no robot geom touches anything, except the
  // fingers touching object `allowed_object` (-1: none). Otherwise `why` (if given) says what
  // is wrong, e.g. "'wrist_3_link' vs 'table'".
  bool isValid(const ArmVector& q, int allowed_object = -1, std::string* why = nullptr) const override;

  const sim::Scene& scene() const { return *scene_; }
  const std::shared_ptr<const sim::Scene>& scenePtr() const { return scene_; }
  // Number of isValid calls so far (all threads).
  long checks() const;

 private:
  sim::World* acquire() const;
  void release(sim::World* world) const;

  std::shared_ptr<const sim::Scene> scene_;
  ArmVector lower_, upper_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<sim::World>> all_;
  mutable std::vector<sim::World*> free_;
  mutable long checks_ = 0;
};

// n uniformly random valid configurations of a table-mounted arm: joints in [-pi, pi], the upper
// arm at or above the horizontal (shoulder lift in [-pi, 0]) and every link above the table top.
// A shoulder below the horizontal hangs the arm over the table's edge, from where a joint goal
// on the other side is often unreachable without passing through the table (measured with
// `graspsim plan scenarios/pick_cylinder.yaml --queries 40`: all 5 failures had a start or goal
// shoulder lift beyond +-2.5 rad; with this restriction 40 of 40 solved). Deterministic in rng.
std::vector<ArmVector> sampleValidConfigurations(const CollisionChecker& checker, int n,
                                                 std::mt19937_64& rng);

}  // namespace graspsim::planner
