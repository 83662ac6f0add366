// The planner's world: the robot, the known static scene (table) and the objects as the planner
// believes them to be (from perception, never the simulator's ground truth), inflated by a
// padding and compiled into a MuJoCo model of its own; plus what changes while a task is
// planned without recompiling: where objects are, which one the gripper holds, how wide the
// gripper is open and which collisions are allowed.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/scene.h"

namespace graspsim::planner {

// Pairs of bodies of the planning model that may touch (MoveIt's allowed collision matrix, by
// body). Symmetric.
class AllowedCollisions {
 public:
  void allow(int body_a, int body_b);
  void forbid(int body_a, int body_b);
  // Every pair between the two groups.
  void allow(const std::vector<int>& group_a, const std::vector<int>& group_b);
  void forbid(const std::vector<int>& group_a, const std::vector<int>& group_b);
  bool allowed(int body_a, int body_b) const;
  bool operator==(const AllowedCollisions&) const = default;

 private:
  std::set<std::pair<int, int>> pairs_;  // (smaller id, larger id)
};

// Planner-owned mjData over one planning model, lent to one check at a time (thread-safe). All
// scenes copied from one PlanningScene share it: with a pool per checker, the stage machine's
// checkers (one per scene change and solution) each made their own, and the pick of
// pick_cylinder seed 1 took 1.79 s wall instead of 0.53 s.
class WorldPool {
 public:
  explicit WorldPool(std::shared_ptr<const sim::Scene> model) : model_(std::move(model)) {}
  // Borrows a World for its lifetime, and returns it also when the borrower throws.
  class Lease {
   public:
    explicit Lease(WorldPool& pool) : pool_(pool), world_(pool.acquire()) {}
    ~Lease() { pool_.release(world_); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    sim::World* world() const { return world_; }

   private:
    WorldPool& pool_;
    sim::World* world_;
  };
  sim::World* acquire();
  void release(sim::World* world);

 private:
  std::shared_ptr<const sim::Scene> model_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<sim::World>> all_;
  std::vector<sim::World*> free_;
};

// An object held by the gripper: it moves with the TCP.
struct AttachedObject {
  int object = -1;                                          // index into the scene's objects
  Eigen::Isometry3d X_TO = Eigen::Isometry3d::Identity();  // its pose in the TCP frame
};

class PlanningScene {
 public:
  // m the table top is raised by. Without it OMPL paths may graze the top, and PD tracking error
  // put the wrist on it in execution (pick_place_cylinder seed 6). Side grasps keep the fingers
  // well above it (the TCP 5 cm below the object's top); low top grasps may be rejected.
  static constexpr double kTablePadding = 0.003;

  // `objects` are what the planner knows (shape, size, pose; mass and friction are ignored);
  // sizes grow by `padding` (m) on every side. The table is solid from its top to the floor,
  // and every object is welded to the world in the model (poses are overridden per check).
  PlanningScene(const scenario::Scenario& scenario, std::vector<scenario::ObjectInstance> objects,
                double padding = 0.01);

  const sim::Scene& model() const { return *model_; }
  const std::shared_ptr<const sim::Scene>& modelPtr() const { return model_; }
  WorldPool& worlds() const { return *worlds_; }
  int objectCount() const { return static_cast<int>(X_WO_.size()); }
  double padding() const { return padding_; }  // m, added to every object's size
  // Index of the object named `name`, -1 if there is none.
  int objectIndex(const std::string& name) const;

  // Where object i is believed to be, unless attached.
  const Eigen::Isometry3d& objectPose(int i) const { return X_WO_.at(i); }
  void setObjectPose(int i, const Eigen::Isometry3d& X_WO);

  // The held object moves with the TCP; touching the gripper's bodies is allowed for it. Against
  // other objects, both padded, it collides only when the unpadded shapes would overlap: its
  // pose in the gripper is known, and neighbours a grasp was squeezed between must not make
  // the lift's start invalid (MoveIt pads attached objects by nothing either).
  void attach(int object, const Eigen::Isometry3d& X_TO);
  // Releases the held object where the TCP (at X_WT) has put it.
  void detach(const Eigen::Isometry3d& X_WT);
  const std::optional<AttachedObject>& attached() const { return attached_; }

  // Opening of the gripper in collision checks, m (default: fully open, the conservative one).
  double gripperWidth() const { return gripper_width_; }
  void setGripperWidth(double width);

  AllowedCollisions& allowedCollisions() { return acm_; }
  const AllowedCollisions& allowedCollisions() const { return acm_; }

  // Body groups that allowed-collision rules are written in.
  std::vector<int> fingerBodies() const;   // both fingers (with their pads)
  std::vector<int> gripperBodies() const;  // gripper base and fingers
  std::vector<int> robotBodies() const;    // every moving robot body
  int objectBody(int i) const { return model_->ids().object_body.at(i); }
  int tableBody() const { return 0; }      // the table is the world body's only geom

 private:
  std::shared_ptr<const sim::Scene> model_;
  std::shared_ptr<WorldPool> worlds_;
  std::vector<Eigen::Isometry3d> X_WO_;
  std::optional<AttachedObject> attached_;
  double gripper_width_ = 0.0;
  double padding_ = 0.0;
  AllowedCollisions acm_;
};

}  // namespace graspsim::planner
