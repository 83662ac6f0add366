// Scene: the compiled MuJoCo model of one SceneInstance (robot + gripper + table + objects +
// cameras), immutable once built and shareable between threads. World: the mutable episode
// state (mjData) over a Scene.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenario/sample.h"
#include "scenario/scenario.h"

namespace graspsim::sim {

// The arm's vectors hold up to kMaxArmDof values in place, so that planning and control loops
// never allocate; their size is the arm's joint count (Scene::armDof, RobotModel::dof).
using ArmVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, scenario::kMaxArmDof, 1>;

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Model indices resolved once at compile time, so that hot loops never look names up.
struct SceneIds {
  std::vector<int> arm_qpos, arm_dof, arm_actuator;  // per arm joint
  int finger_left_qpos = -1, finger_right_qpos = -1;
  int finger_left_dof = -1, finger_right_dof = -1;
  int gripper_actuator = -1;
  int tcp_site = -1, flange_site = -1;
  int base_body = -1, gripper_body = -1;
  int pad_left_geom = -1, pad_right_geom = -1;
  int finger_left_body = -1, finger_right_body = -1;
  int table_geom = -1;
  std::vector<int> object_body, object_geom, object_qpos, object_dof;  // per object; qpos, dof -1 if fixed
  std::vector<int> camera;                                              // per scene camera
  int first_robot_body = -1, last_robot_body = -1;  // robot bodies are a contiguous id range
};

class Scene {
 public:
  // Composes the MJCF from the instance and compiles it. Throws SceneError with MuJoCo's
  // message (and the file names involved) on failure, and with every robot part that
  // robot.names names and the model lacks or has of the wrong kind, at their YAML lines.
  static std::shared_ptr<const Scene> compile(const scenario::SceneInstance& instance);
  ~Scene();
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  const mjModel* model() const { return model_; }
  const scenario::SceneInstance& instance() const { return instance_; }
  const SceneIds& ids() const { return ids_; }
  const std::string& xml() const { return xml_; }  // the generated top-level MJCF
  // What loading the robot model changed ("file:line: note: ..."): keyframes dropped, servos
  // used as motors, default armature. The CLI prints them once.
  const std::vector<std::string>& notes() const { return notes_; }

  bool isRobotBody(int body) const {
    return body >= ids_.first_robot_body && body <= ids_.last_robot_body;
  }
  int armDof() const { return static_cast<int>(ids_.arm_qpos.size()); }
  // Joint limits and torque limits of the arm, from the model.
  ArmVector armLowerLimits() const;
  ArmVector armUpperLimits() const;
  ArmVector armTorqueLimits() const;
  double maxGripperWidth() const;  // m

 private:
  Scene() = default;
  mjModel* model_ = nullptr;
  scenario::SceneInstance instance_;
  SceneIds ids_;
  std::string xml_;
  std::vector<std::string> notes_;
};

// Episode state. Starts with the arm at the scenario's home configuration, the gripper open and
// every object at rest at its sampled pose.
class World {
 public:
  explicit World(std::shared_ptr<const Scene> scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Scene& scene() const { return *scene_; }
  const mjModel* model() const { return scene_->model(); }
  mjData* data() { return data_; }
  const mjData* data() const { return data_; }

  ArmVector armQ() const;
  ArmVector armQd() const;
  void setArmQ(const ArmVector& q);          // also zeroes the arm velocities; call forward()
  double gripperWidth() const;              // opening between the pads, m
  Eigen::Isometry3d tcpPose() const;        // X_WT (valid after forward or step)
  Eigen::Isometry3d objectPose(int object) const;
  void forward();                           // mj_forward

 private:
  std::shared_ptr<const Scene> scene_;
  mjData* data_ = nullptr;
};

Eigen::Isometry3d sitePose(const mjModel* m, const mjData* d, int site);

}  // namespace graspsim::sim
