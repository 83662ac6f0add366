// Task: the root of a stage tree. plan() enumerates complete solutions and ranks them by cost.
#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "planner/task/containers.h"

namespace graspsim::planner::task {

enum class TaskStatus {
  kSuccess,   // at least one complete solution (the search may have been cut short)
  kFailed,    // the search was exhaustive and found none
  kTimedOut,  // none found before the task deadline or a stage's budget cut the search
};
const char* toString(TaskStatus status);

struct TaskResult {
  TaskStatus status = TaskStatus::kFailed;
  std::string comment;
  std::vector<SolutionSequence> solutions;  // complete, cheapest first
};

class Task {
 public:
  explicit Task(std::string name) : root_(std::move(name)) {}

  // Adds a stage at the end of the task's serial pipeline and returns it.
  Stage& add(std::unique_ptr<Stage> stage) { return root_.add(std::move(stage)); }
  template <class S, class... Args>
  S& emplace(Args&&... args) {
    return root_.emplace<S>(std::forward<Args>(args)...);
  }

  // The task's serial pipeline, for builders that add stages through the Container interface.
  Container& root() { return root_; }
  // Wall-time budget of plan(); checked between stage calls.
  void setTimeout(std::chrono::nanoseconds budget) { timeout_ = budget; }

  // Forgets any previous plan and searches until `max_solutions` complete solutions are found,
  // the stages are exhausted or the timeout passes.
  TaskResult plan(std::size_t max_solutions = kUnlimited);

  // The stage tree with the statistics of the last plan.
  StageReport report() const { return root_.report(); }

 private:
  SerialContainer root_;
  std::chrono::nanoseconds timeout_ = std::chrono::nanoseconds::max();
};

}  // namespace graspsim::planner::task
