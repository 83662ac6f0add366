// Arm-configuration validity through MuJoCo collision detection on planner-owned data.
// Thread-safe: each call borrows an mjData from a pool, so any number of threads may check
// concurrently against the same planning scene.
#pragma once

#include <memory>
#include <atomic>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/planning_scene.h"
#include "sim/scene.h"

namespace graspsim::planner {

using sim::ArmVector;

// What the motion planner asks of a configuration; CollisionChecker is the real one, tests use
// stand-ins. Implementations must be thread-safe.
class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  virtual bool isValid(const ArmVector& q, std::string* why = nullptr) const = 0;
};

// Checks configurations against one state of a planning scene (a copy of it is kept: build a
// new checker when the scene changes, e.g. after an attach). The geom pairs that can touch are
// listed once at construction, from MuJoCo's own filters (weld and parent bodies, <exclude>,
// contype/conaffinity) and the scene's allowed collisions; a check places the geoms with
// mj_kinematics and tests the pairs with MuJoCo's collision functions, stopping at the first
// contact: 3.7x faster than mj_collision on the same model (bench/planning_bench).
class CollisionChecker : public ValidityChecker {
 public:
  explicit CollisionChecker(PlanningScene scene);
  ~CollisionChecker() override;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when q is within the joint limits and no listed pair touches. Otherwise `why` (if
  // given) says what is wrong, e.g. "'wrist_3_link' vs 'table'".
  bool isValid(const ArmVector& q, std::string* why = nullptr) const override;

  // Distance (m) from the robot (and what it holds) to the nearest obstacle at q, up to
  // `max_distance` (returned when nothing is nearer); negative when they penetrate. Self pairs
  // do not count: some links always sit a few millimetres apart. Uses MuJoCo's collision functions with
  // max_distance as the margin, so it is exact for primitive pairs and as good as MPR for the
  // others.
  double clearance(const ArmVector& q, double max_distance) const;

  const PlanningScene& planningScene() const { return planning_scene_; }
  const sim::Scene& scene() const { return planning_scene_.model(); }
  struct GeomPair {
    int geom1, geom2;  // the robot's (or the held object's) first, as `why` names them
    double allowed_depth = 0.0;  // m of penetration that is not a collision (padded vs padded)
    bool self = false;           // both on the robot (the held object counts as the robot's)
  };
  // The geom pairs a check tests, in order.
  const std::vector<GeomPair>& pairs() const { return pairs_; }
  int pairCount() const { return static_cast<int>(pairs_.size()); }
  // Number of collision tests so far (all threads; configurations outside the joint limits
  // are rejected before and not counted).
  long checks() const;

 private:
  void listPairs();
  void requireArmSize(const ArmVector& q) const;  // throws std::logic_error unless q is the arm's size
  // Arm at q, fingers at the scene's width, every geom placed (objects as the scene has them).
  void placeGeoms(const ArmVector& q, mjData* d) const;
  // Writes the object geoms' poses (moved and attached objects) after mj_kinematics.
  void placeObjects(mjData* d) const;

  PlanningScene planning_scene_;
  ArmVector lower_, upper_;
  std::vector<GeomPair> pairs_;
  mutable std::atomic<long> checks_{0};
};

// n uniformly random valid configurations of a table-mounted arm: joints in [-pi, pi], the upper
// arm at or above the horizontal (shoulder lift in [-pi, 0]) and every link above the table top.
// A shoulder below the horizontal hangs the arm over the table's edge, from where a joint goal
// on the other side is often unreachable without passing through the table (measured with
// `graspsim plan scenarios/pick_cylinder.yaml --queries 40`: all 5 failures had a start or goal
// shoulder lift beyond +-2.5 rad; with this restriction 40 of 40 solved). Deterministic in rng.
// Gives up after 100000 + 2000 n draws (a robot whose links can never clear the table, such as
// a base far below the table top, made this loop forever) and throws NoValidConfiguration.
std::vector<ArmVector> sampleValidConfigurations(const CollisionChecker& checker, int n,
                                                 std::mt19937_64& rng);

class NoValidConfiguration : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspsim::planner
