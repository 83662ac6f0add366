// Episode observers: a plugin's measurements of an episode as it runs, which land in
// result.json under plugins.<name>. A scenario names the ones it wants (`observers: [NAME]`),
// a program adds more (RunOptions::observers); each episode makes fresh instances. An observer
// sees the true world (not what perception found) and cannot change it.
//
//   class MaxTcpSpeed : public graspsim::Observer {
//     void stepped(const graspsim::WorldView& w) override { ... }
//     std::map<std::string, double> metrics() const override { return {{"max_tcp_speed_mps", max_}}; }
//   };
//   registry.addObserver("max_tcp_speed", [] { return std::make_unique<MaxTcpSpeed>(); });
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

namespace graspsim {

struct ObjectView {
  std::string name;  // as the scenario's draw names it ("can", "clutter_2")
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // the true pose, world frame
};

// The simulated world at a moment of the episode.
struct WorldView {
  double time = 0.0;             // simulated s since the episode began
  std::vector<double> q, qd;     // the arm's joints, rad and rad/s
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  // the TCP's pose, world frame
  double gripper_width = 0.0;    // opening between the pads, m
  std::vector<ObjectView> objects;
  int target = -1;               // the target's index in objects
};

// A stage of the plan as it was executed.
struct ExecutedStageView {
  std::string name;
  bool ok = false;  // its physical checks passed
  double start_s = 0.0, end_s = 0.0;
  std::string comment;
};

class Observer {
 public:
  virtual ~Observer() = default;
  // The scene is built and at rest, before the first look.
  virtual void started(const WorldView& world) { (void)world; }
  virtual void stageBegan(const std::string& stage, double time) {
    (void)stage;
    (void)time;
  }
  virtual void stageEnded(const ExecutedStageView& stage) { (void)stage; }
  // Every stepInterval() control steps (the controller runs at 1 kHz): 1 is every step.
  virtual int stepInterval() const { return 10; }
  virtual void stepped(const WorldView& world) { (void)world; }
  // The episode is judged: its outcome's name ("success", "dropped", ...).
  virtual void finished(const std::string& outcome, const WorldView& world) {
    (void)outcome;
    (void)world;
  }
  // Read once after finished(): name -> finite number, under plugins.<name> in result.json.
  virtual std::map<std::string, double> metrics() const = 0;
};

}  // namespace graspsim
