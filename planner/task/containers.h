// Containers compose stages: SerialContainer (in sequence), Alternatives (all children on the
// same input) and Fallbacks (children in order until one yields a solution).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planner/task/stage.h"

namespace graspsim::planner::task {

class Container : public Stage {
 public:
  using Stage::Stage;

  // Adds a child at the end and returns it.
  Stage& add(std::unique_ptr<Stage> child);
  template <class S, class... Args>
  S& emplace(Args&&... args) {
    return static_cast<S&>(add(std::make_unique<S>(std::forward<Args>(args)...)));
  }

  StageReport report() const override;

 protected:
  // As its first child: a container without children needs a start it cannot use.
  bool needsStart() const override;
  void validate(std::vector<std::string>& errors) const override;
  void reset() override;
  // A container's compute time is its children's: work done downstream of it is not its own.
  Clock::duration elapsed() const final;

  // Runs a child through the Stage interface, which containers of other types cannot reach.
  static bool runChild(Stage& child, const InterfaceState* start, RunContext& ctx,
                       const Sink& sink) {
    return child.run(start, ctx, sink);
  }
  // Whether all children agree whether a start state is needed; appends an error if not.
  void validateSameStart(std::vector<std::string>& errors) const;

  std::vector<std::unique_ptr<Stage>> children_;
};

// Children in sequence: each solution of a child is extended depth-first through the following
// children. A Connecting child bridges the solutions before it and the solutions of the
// generator-rooted children after it; those are enumerated once per plan. A run of
// PropagatingBackward children, first or right after a Connecting child, extends each solution
// of the generator-rooted child after it towards its start (nearest first), so a container
// beginning with one, [approach <- grasps -> lift], is generator-rooted too.
class SerialContainer : public Container {
 public:
  using Container::Container;
  StageKind kind() const final { return StageKind::kSerialContainer; }

 protected:
  // As the first child that is not backward: backward children take no start, only an end.
  bool needsStart() const override;
  void validate(std::vector<std::string>& errors) const override;
  void reset() override;
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) override;

 private:
  void validateBackward(std::size_t index, std::vector<std::string>& errors) const;
  // Extends `prefix` (ending in `end`, nullptr before the first child) through children from
  // `index` on; complete sequences go to `done`, failures to `out`. False: stop.
  bool extend(std::size_t index, const SolutionSequence& prefix, const InterfaceState* end,
              RunContext& ctx, Output& out, const Sink& done);
  // Extends `suffix` backward through the children from `first` to `index - 1`, nearest first,
  // then forward from `next` on. Nothing precedes a backward run in its branch: it begins the
  // container or the goal side of a connector.
  bool extendBackward(std::size_t first, std::size_t index, std::size_t next,
                      const SolutionSequence& suffix, RunContext& ctx, Output& out,
                      const Sink& done);
  bool connect(std::size_t index, const SolutionSequence& prefix, const InterfaceState& from,
               RunContext& ctx, Output& out, const Sink& done);

  // Solutions of the children after each Connecting child, ranked by cost, by its index.
  std::map<std::size_t, std::vector<SolutionSequence>> goal_sides_;
};

// Every child is tried on the same input; all their solutions are kept, cheapest first.
class Alternatives : public Container {
 public:
  using Container::Container;
  StageKind kind() const final { return StageKind::kAlternatives; }

 protected:
  void validate(std::vector<std::string>& errors) const override;
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) override;
};

// Children in order on the same input: the first child that yields a solution wins and later
// children are not run for that input. Failures are passed on only when no child succeeded.
class Fallbacks : public Container {
 public:
  using Container::Container;
  StageKind kind() const final { return StageKind::kFallbacks; }

 protected:
  void validate(std::vector<std::string>& errors) const override;
  bool run(const InterfaceState* start, RunContext& ctx, const Sink& sink) override;
};

}  // namespace graspsim::planner::task
