// Mock stages of the task core, after MoveIt Task Constructor's stage_mockups.h: generators,
// propagators, backward stages and connectors whose states are labels and whose decisions are
// given per test. No robot, no MuJoCo.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "planner/task/task.h"

namespace graspsim::planner::task {

// Mock states are the path that led to them, e.g. "grasp1>ik".
inline const std::string& label(const InterfaceState& s) { return s.get<std::string>(); }

// Spawns states "<name><k>" at the given costs, one per call.
class MockGenerator : public Generator {
 public:
  MockGenerator(std::string name, std::vector<double> costs)
      : Generator(std::move(name)), costs_(std::move(costs)) {}
  int calls = 0;

 protected:
  std::optional<SubTrajectory> spawn() override {
    if (next_ == costs_.size()) return std::nullopt;
    ++calls;
    SubTrajectory s;
    s.end = InterfaceState(name() + std::to_string(next_));
    s.cost = costs_[next_++];
    return s;
  }
  void restart() override {
    next_ = 0;
    calls = 0;
  }

 private:
  std::vector<double> costs_;
  std::size_t next_ = 0;
};

// Decides per input state; counts its calls.
class MockPropagator : public PropagatingForward {
 public:
  using Decide = std::function<SubTrajectory(const std::string& input)>;
  MockPropagator(std::string name, Decide decide)
      : PropagatingForward(std::move(name)), decide_(std::move(decide)) {}
  int calls = 0;

 protected:
  std::vector<SubTrajectory> propagate(const InterfaceState& start) override {
    ++calls;
    SubTrajectory s = decide_(label(start));
    if (!s.failed()) s.end = InterfaceState(label(start) + ">" + name());
    return {s};
  }

 private:
  Decide decide_;
};

inline MockPropagator::Decide succeed(double cost) {
  return [cost](const std::string&) {
    SubTrajectory s;
    s.cost = cost;
    return s;
  };
}

// Fails for the inputs named in `rejected` with `comment`, succeeds at `cost` otherwise.
inline MockPropagator::Decide reject(std::set<std::string> rejected, std::string comment, double cost) {
  return [=](const std::string& input) {
    if (rejected.count(input)) return SubTrajectory::failure(comment);
    SubTrajectory s;
    s.cost = cost;
    return s;
  };
}

// Sleeps, then fails: a stage that only costs time.
inline MockPropagator::Decide slowFailure(std::chrono::milliseconds duration) {
  return [duration](const std::string&) {
    std::this_thread::sleep_for(duration);
    return SubTrajectory::failure("too slow to help");
  };
}

// Decides per end state, like MockPropagator; each of its `results` solutions starts in
// "<end><<name>" ("<end><<name>#k" after the first) at the decided cost + k.
class MockBackward : public PropagatingBackward {
 public:
  MockBackward(std::string name, MockPropagator::Decide decide, int results = 1)
      : PropagatingBackward(std::move(name)), decide_(std::move(decide)), results_(results) {}
  int calls = 0;

 protected:
  std::vector<SubTrajectory> propagate(const InterfaceState& end) override {
    ++calls;
    SubTrajectory s = decide_(label(end));
    if (s.failed()) return {s};
    std::vector<SubTrajectory> solutions;
    for (int k = 0; k < results_; ++k) {
      std::string start = label(end) + "<" + name();
      if (k > 0) start += '#' + std::to_string(k);
      SubTrajectory solution = s;
      solution.start = InterfaceState(std::move(start));
      solution.cost += k;
      solutions.push_back(std::move(solution));
    }
    return solutions;
  }

 private:
  MockPropagator::Decide decide_;
  int results_;
};

// Connects at `cost`, except towards the states named in `unreachable`.
class MockConnector : public Connecting {
 public:
  MockConnector(std::string name, double cost, std::set<std::string> unreachable = {})
      : Connecting(std::move(name)), cost_(cost), unreachable_(std::move(unreachable)) {}
  std::vector<std::pair<std::string, std::string>> calls;

 protected:
  SubTrajectory connect(const InterfaceState& from, const InterfaceState& to) override {
    calls.emplace_back(label(from), label(to));
    if (unreachable_.count(label(to))) return SubTrajectory::failure("no path to " + label(to));
    SubTrajectory s;
    s.cost = cost_;
    return s;
  }

 private:
  double cost_;
  std::set<std::string> unreachable_;
};

}  // namespace graspsim::planner::task
