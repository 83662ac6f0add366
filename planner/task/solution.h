// Solutions of stages: one stage's SubTrajectory, a container's SolutionSequence. Failures are
// solutions too (infinite cost, comment kept), so a task can explain where its branches died.
#pragma once

#include <any>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "planner/task/interface_state.h"

namespace graspsim::planner::task {

inline constexpr double kFailureCost = std::numeric_limits<double>::infinity();

// One stage's result: from `start` to `end` at `cost`. `trajectory` is the segment the robot
// stages produce (joint trajectory, gripper command, attach/detach); the core only carries it.
// A generator's SubTrajectory spawns a state: start and end are the same.
struct SubTrajectory {
  InterfaceState start;
  InterfaceState end;
  double cost = 0.0;
  std::string comment;
  std::any trajectory;
  std::string stage;       // name of the stage that computed it; filled in by the stage
  std::string stage_path;  // its path in the task tree (Stage::path)

  static SubTrajectory failure(std::string comment) {
    SubTrajectory s;
    s.cost = kFailureCost;
    s.comment = std::move(comment);
    return s;
  }
  bool failed() const { return cost == kFailureCost; }
};

// A container's solution: its sub-solutions in execution order, cost the sum of theirs.
// A failed sequence ends with the failing step and carries its comment ("Stage: reason"); when
// a backward stage failed, it starts with the failing step, followed by the steps it extended.
struct SolutionSequence {
  std::vector<SubTrajectory> steps;
  double cost = 0.0;
  std::string comment;

  bool failed() const { return cost == kFailureCost; }
  // Both need at least one step.
  const InterfaceState& start() const { return steps.front().start; }
  const InterfaceState& end() const { return steps.back().end; }

  // Appends `tail`: costs add; a failure in `tail` makes the whole a failure with its comment.
  SolutionSequence& operator+=(const SolutionSequence& tail) {
    steps.insert(steps.end(), tail.steps.begin(), tail.steps.end());
    cost += tail.cost;
    if (tail.failed()) comment = tail.comment;
    return *this;
  }
  friend SolutionSequence operator+(SolutionSequence head, const SolutionSequence& tail) {
    head += tail;
    return head;
  }
};

}  // namespace graspsim::planner::task
