// The scenario's `task:` section as a stage tree: the pick and pick_place pipelines, or a custom
// tree written in the YAML, over the robot stages of planner/stages.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "planner/stages/robot_stages.h"
#include "planner/task/task.h"
#include "runner/plugin_stages.h"
#include "scenario/scenario.h"

namespace graspsim::runner {

// What the task is built from: the state the robot is in, what perception proposed, and where
// a held object may be put down.
struct TaskInputs {
  planner::stages::StageContext* context = nullptr;  // outlives the task
  planner::task::InterfaceState current;             // RobotState: configuration and scene now
  std::vector<planner::stages::GraspOption> grasps;  // for the target, best first
  std::vector<Eigen::Isometry3d> place_poses;        // of the target on the table, best first
  common::SourceLoc where;                              // of the task section, for errors
  PluginStageFault* plugin_fault = nullptr;  // where a plugin's stage records its fault; needed by one
};

// A custom tree that cannot be built (a stage the simulated robot cannot do); names the file,
// line and key.
class TaskBuildError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws TaskBuildError, and PluginFailure when a plugin cannot make one of its stages.
std::unique_ptr<planner::task::Task> buildTask(const scenario::Scenario& scenario, const TaskInputs& inputs);

// The custom stage types the builder can build, for the test that holds them
// to the stage catalogue.
std::vector<scenario::StageType> buildableStageTypes();

// Candidate places for the target: the `count` points of a 3 x 3 grid over the place region
// nearest its centre, with the target's base `clearance` above the table, its perceived
// orientation turned by `yaw` (rad) about the vertical.
std::vector<Eigen::Isometry3d> placePoses(const scenario::PlaceSpec& place, double table_height, double object_height,
                                          const Eigen::Matrix3d& R_WO, double yaw, int count = 3,
                                          double clearance = 0.005);

}  // namespace graspsim::runner
