#include "planner/task/task.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace graspsim::planner::task {

const char* toString(TaskStatus status) {
  switch (status) {
    case TaskStatus::kSuccess: return "success";
    case TaskStatus::kFailed: return "failed";
    case TaskStatus::kTimedOut: return "timed_out";
  }
  return "unknown";
}

TaskResult Task::plan(std::size_t max_solutions) {
  const Clock::time_point begin = Clock::now();
  // Through the Stage interface, which Task is a friend of.
  Stage& root = root_;
  root.reset();
  TaskResult result;

  std::vector<std::string> errors;
  root.validate(errors);
  if (root.needsStart()) {
    errors.push_back(root_.name() + ": the first stage must generate its own start state");
  }
  if (!errors.empty()) {
    result.comment = "invalid task:";
    for (const std::string& e : errors) {
      result.comment += "\n  ";
      result.comment += e;
    }
    return result;
  }

  RunContext ctx;
  // Clamped: a huge timeout must not overflow the time point.
  if (timeout_ < Clock::time_point::max() - begin) ctx.deadline = begin + timeout_;
  root_.setMaxSolutions(max_solutions);
  std::vector<std::string> failures;
  root.run(nullptr, ctx, [&](SolutionSequence s) {
    if (s.failed()) {
      if (failures.empty()) failures.push_back(s.comment);
    } else {
      result.solutions.push_back(std::move(s));
    }
    return true;
  });
  std::stable_sort(result.solutions.begin(), result.solutions.end(),
                   [](const SolutionSequence& a, const SolutionSequence& b) { return a.cost < b.cost; });

  const StageReport report = root_.report();
  char summary[160];
  std::snprintf(summary, sizeof summary, "%zu solutions, %zu failures in %.1f ms",
                result.solutions.size(), report.failures,
                std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
  result.comment = summary;
  if (!result.solutions.empty()) {
    result.status = TaskStatus::kSuccess;
    if (ctx.timed_out) result.comment += "; search cut short by a timeout";
  } else {
    result.status = ctx.timed_out ? TaskStatus::kTimedOut : TaskStatus::kFailed;
    if (ctx.timed_out) result.comment += "; timed out";
    if (!failures.empty()) {
      result.comment += "; first failure: ";
      result.comment += failures.front();
    }
  }
  return result;
}

}  // namespace graspsim::planner::task
