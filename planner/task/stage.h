// Stages of a task, after MoveIt Task Constructor: generators spawn states, forward propagators
// extend a state into a new one, backward propagators compute from a generated state the motion
// that leads to it (an approach ending in a grasp), connectors bridge the end of one stage and
// the start of the next. Containers (containers.h) compose stages; Task (task.h) is the root.
//
// Scheduling is depth-first and push-style: a stage hands each solution (or failure) to the
// consumer as soon as it has it, and the consumer extends it through the following stages
// before asking for the next. A consumer returns false when it wants no more.
#pragma once

#include <chrono>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "planner/task/report.h"
#include "planner/task/solution.h"

namespace graspsim::planner::task {

using Clock = std::chrono::steady_clock;


enum class StageStatus { kNotRun, kSucceeded, kFailed, kTimedOut };
const char* toString(StageStatus status);

inline constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();

// Shared by all stages during one Task::plan.
struct RunContext {
  Clock::time_point deadline = Clock::time_point::max();
  // Some call was refused for a timeout: the search was not exhaustive.
  bool timed_out = false;
};

// Receives one solution or failure; returns false when it wants no more.
using Sink = std::function<bool(SolutionSequence)>;

class Stage {
 public:
  explicit Stage(std::string name) : name_(std::move(name)) {}
  virtual ~Stage() = default;
  Stage(const Stage&) = delete;
  Stage& operator=(const Stage&) = delete;

  const std::string& name() const { return name_; }
  // The names from the root container down to this stage: "pick/grasp/close gripper".
  std::string path() const { return parent_ != nullptr ? parent_->path() + "/" + name_ : name_; }
  virtual StageKind kind() const = 0;

  // The stage stops producing after `n` solutions (failures do not count).
  void setMaxSolutions(std::size_t n) { max_solutions_ = n; }
  // Budget for the stage's compute time; checked between calls, so a call in progress finishes.
  void setTimeout(std::chrono::nanoseconds budget) { timeout_ = budget; }

  StageStatus status() const;
  virtual StageReport report() const;

 protected:
  friend class Container;
  friend class SerialContainer;
  friend class Task;

  // Whether the stage takes its start state from its predecessor (generators do not).
  virtual bool needsStart() const = 0;
  // Appends structural errors ("where: what") to `errors`.
  virtual void validate(std::vector<std::string>& errors) const { (void)errors; }
  // Forgets the results of a previous plan.
  virtual void reset();
  // Pushes this stage's solutions and failures for `start` (nullptr for stages that do not need
  // one) into `sink`; returns false iff `sink` asked to stop.
  virtual bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) = 0;
  // Compute time spent so far in this plan.
  virtual Clock::duration elapsed() const { return elapsed_; }

  // Whether another call may be made: the task deadline, this stage's budget and its
  // max_solutions allow it. A refusal for time marks the stage and the context timed out.
  bool mayCompute(RunContext& ctx);
  // Measures a call of a hook into this stage's compute time, also when the hook throws.
  template <class Call>
  auto timed(Call&& call) {
    const Clock::time_point begin = Clock::now();
    struct AddElapsed {
      Clock::duration& total;
      Clock::time_point begin;
      ~AddElapsed() { total += Clock::now() - begin; }
    } add{elapsed_, begin};
    return call();
  }

  // Forwards a stage's outputs to its consumer, recording them in the stage's statistics.
  class Output {
   public:
    Output(Stage& stage, const Sink& sink) : stage_(stage), sink_(sink) {}
    // False when no more is wanted: by the consumer, or by the stage (max_solutions reached).
    bool push(SolutionSequence solution);
    bool consumerStopped() const { return consumer_stopped_; }

   private:
    Stage& stage_;
    const Sink& sink_;
    bool consumer_stopped_ = false;
  };

  // Wraps a primitive stage's SubTrajectory into a one-step sequence, naming the stage in its
  // failure comment. A NaN cost is a stage's bug: it becomes a failure rather than poisoning
  // the ranking.
  SolutionSequence wrap(SubTrajectory step) const;
  // A hook's exception becomes a failure: a stage's error must not abort the whole plan.
  static SubTrajectory threwFailure(const std::exception& e);

  std::size_t calls_ = 0;  // runs of this stage in the current plan; counted by each run()

 private:
  static constexpr std::size_t kMaxComments = 20;

  std::string name_;
  const Stage* parent_ = nullptr;  // the container holding it (set by Container::add)
  std::size_t max_solutions_ = kUnlimited;
  std::optional<Clock::duration> timeout_;
  Clock::duration elapsed_{};
  bool timed_out_ = false;  // a call was refused: task deadline or stage budget
  std::size_t solutions_ = 0;
  std::size_t failures_ = 0;
  std::optional<double> min_cost_;
  std::optional<double> max_cost_;
  std::vector<std::string> comments_;
};

// Spawns states from nothing: the current state, grasp candidates, ... Called until it returns
// std::nullopt; each call yields one state (in the SubTrajectory's `end`) or a failure.
class Generator : public Stage {
 public:
  using Stage::Stage;
  StageKind kind() const final { return StageKind::kGenerator; }

 protected:
  virtual std::optional<SubTrajectory> spawn() = 0;
  // Called before each plan: start the enumeration again.
  virtual void restart() {}

 private:
  bool needsStart() const final { return false; }
  void reset() final;
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) final;
};

// Computes, from a start state, solutions that end in new states (e.g. IK, a Cartesian move).
// An empty result counts as a failure.
class PropagatingForward : public Stage {
 public:
  using Stage::Stage;
  StageKind kind() const final { return StageKind::kPropagatingForward; }

 protected:
  virtual std::vector<SubTrajectory> propagate(const InterfaceState& start) = 0;

 private:
  bool needsStart() const final { return true; }
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) final;
};

// Computes, from an end state, solutions that start in new states: the approach that ends in a
// generated grasp. Lives inside a SerialContainer, in a run of backward stages that begins the
// container or follows a Connecting stage and ends at a generator-rooted stage, whose solutions
// it extends towards their start. An empty result counts as a failure.
class PropagatingBackward : public Stage {
 public:
  using Stage::Stage;
  StageKind kind() const final { return StageKind::kPropagatingBackward; }

 protected:
  // The base sets each result's `end` to `end` (overwriting it): the stage fills in `start`.
  virtual std::vector<SubTrajectory> propagate(const InterfaceState& end) = 0;

 private:
  friend class SerialContainer;
  // It takes no start from its predecessor: its end state comes from the stage after it.
  bool needsStart() const final { return false; }
  // Backward stages are run by their SerialContainer through runBackward.
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) final;
  bool runBackward(const InterfaceState& end, RunContext& ctx, const Sink& sink);
};

// Bridges the end state of the previous stage and the start state of the next (e.g. a free-space
// motion). Lives inside a SerialContainer, between a stage and a generator-rooted stage.
class Connecting : public Stage {
 public:
  using Stage::Stage;
  StageKind kind() const final { return StageKind::kConnecting; }
  // At most n connections from each start, tried in the goals' cost order (the overall limit is
  // setMaxSolutions): with 1, each start gets the cheapest goal that can be reached.
  void setMaxSolutionsPerStart(std::size_t n) { max_per_start_ = n; }
  std::size_t maxSolutionsPerStart() const { return max_per_start_; }

 protected:
  virtual SubTrajectory connect(const InterfaceState& from, const InterfaceState& to) = 0;
  // Whether the two states can be bridged at all (MTC's Connecting::compatible), e.g. both hold
  // the object the same way. Incompatible pairs are skipped, not failed: when goal states of
  // several grasps meet starts of several grasps, most pairs are simply not meant for each
  // other.
  virtual bool compatible(const InterfaceState& from, const InterfaceState& to) const {
    (void)from;
    (void)to;
    return true;
  }

 private:
  friend class SerialContainer;
  bool needsStart() const final { return true; }
  // Connecting stages are run by their SerialContainer through connectStates.
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) final;
  bool connectStates(const InterfaceState& from, const InterfaceState& to, RunContext& ctx,
                     const Sink& sink);
  // A start that no goal state is compatible with: one failure saying so.
  bool noCompatibleGoal(const InterfaceState& from, const Sink& sink);
  std::size_t max_per_start_ = kUnlimited;
};

}  // namespace graspsim::planner::task
