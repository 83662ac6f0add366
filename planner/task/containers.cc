#include "planner/task/containers.h"

#include <algorithm>
#include <utility>

namespace graspsim::planner::task {
namespace {

void sortByCost(std::vector<SolutionSequence>& solutions) {
  std::stable_sort(solutions.begin(), solutions.end(),
                   [](const SolutionSequence& a, const SolutionSequence& b) { return a.cost < b.cost; });
}

std::string where(const Stage& stage) {
  std::string s = stage.name();
  s += " (";
  s += toString(stage.kind());
  s += ")";
  return s;
}

}  // namespace

Stage& Container::add(std::unique_ptr<Stage> child) {
  children_.push_back(std::move(child));
  return *children_.back();
}

StageReport Container::report() const {
  StageReport r = Stage::report();
  for (const auto& child : children_) r.children.push_back(child->report());
  return r;
}

bool Container::needsStart() const { return children_.empty() || children_.front()->needsStart(); }

void Container::validate(std::vector<std::string>& errors) const {
  if (children_.empty()) errors.push_back(where(*this) + ": has no children");
  for (const auto& child : children_) child->validate(errors);
}

void Container::reset() {
  Stage::reset();
  for (const auto& child : children_) child->reset();
}

Clock::duration Container::elapsed() const {
  Clock::duration total{};
  for (const auto& child : children_) total += child->elapsed();
  return total;
}

void Container::validateSameStart(std::vector<std::string>& errors) const {
  for (const auto& child : children_) {
    if (child->kind() == StageKind::Connecting) {
      errors.push_back(where(*this) + ": " + child->name() +
                       " is Connecting; connectors belong in a SerialContainer");
    } else if (child->needsStart() != needsStart()) {
      errors.push_back(where(*this) + ": " + child->name() +
                       (child->needsStart() ? " needs a start state and " : " generates its start and ") +
                       children_.front()->name() + " does not");
    }
  }
}

// --- SerialContainer -------------------------------------------------------------------------

void SerialContainer::validate(std::vector<std::string>& errors) const {
  Container::validate(errors);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const Stage& child = *children_[i];
    const bool after_connector = i > 0 && children_[i - 1]->kind() == StageKind::Connecting;
    if (child.kind() == StageKind::Connecting && (i == 0 || i + 1 == children_.size())) {
      errors.push_back(where(*this) + ": " + child.name() +
                       " is Connecting and needs a stage before and after it");
    } else if (after_connector && child.needsStart()) {
      errors.push_back(where(*this) + ": " + child.name() +
                       " follows a Connecting stage and must generate its own start");
    } else if (i > 0 && !after_connector && !child.needsStart()) {
      errors.push_back(where(*this) + ": " + child.name() +
                       " generates states in the middle; put a Connecting stage before it");
    }
  }
}

void SerialContainer::reset() {
  Container::reset();
  goal_sides_.clear();
}

bool SerialContainer::run(const InterfaceState* start, RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  const Sink done = [&](SolutionSequence complete) { return out.push(std::move(complete)); };
  extend(0, SolutionSequence{}, start, ctx, out, done);
  return !out.consumerStopped();
}

bool SerialContainer::extend(std::size_t index, const SolutionSequence& prefix,
                             const InterfaceState* end, RunContext& ctx, Output& out,
                             const Sink& done) {
  if (index == children_.size()) return done(prefix);
  if (!mayCompute(ctx)) return false;
  Stage& child = *children_[index];
  if (child.kind() == StageKind::Connecting) return connect(index, prefix, *end, ctx, out, done);
  runChild(child, end, ctx, [&](SolutionSequence part) {
    SolutionSequence joined = prefix + part;
    if (joined.failed()) return out.push(std::move(joined));
    return extend(index + 1, joined, &joined.end(), ctx, out, done);
  });
  // The child stops early only when asked to from here, and then so does this branch.
  return !out.consumerStopped() && mayCompute(ctx);
}

bool SerialContainer::connect(std::size_t index, const SolutionSequence& prefix,
                              const InterfaceState& from, RunContext& ctx, Output& out,
                              const Sink& done) {
  auto goal_side = goal_sides_.find(index);
  if (goal_side == goal_sides_.end()) {
    // The children after the connector do not depend on the prefix: enumerate them once.
    std::vector<SolutionSequence> goals;
    extend(index + 1, SolutionSequence{}, nullptr, ctx, out, [&](SolutionSequence goal) {
      goals.push_back(std::move(goal));
      return true;
    });
    sortByCost(goals);
    goal_side = goal_sides_.emplace(index, std::move(goals)).first;
  }
  auto& connector = static_cast<Connecting&>(*children_[index]);
  for (const SolutionSequence& goal : goal_side->second) {
    if (!mayCompute(ctx)) return false;
    bool more = true;
    connector.connectStates(from, goal.start(), ctx, [&](SolutionSequence bridge) {
      SolutionSequence joined = prefix + bridge;
      more = joined.failed() ? out.push(std::move(joined)) : done(joined + goal);
      return more;
    });
    if (!more) return false;
  }
  return true;
}

// --- Alternatives ----------------------------------------------------------------------------

void Alternatives::validate(std::vector<std::string>& errors) const {
  Container::validate(errors);
  validateSameStart(errors);
}

bool Alternatives::run(const InterfaceState* start, RunContext& ctx, const Sink& sink) {
  ++calls_;
  std::vector<SolutionSequence> solutions;
  std::vector<SolutionSequence> failures;
  for (const auto& child : children_) {
    if (!mayCompute(ctx)) break;
    runChild(*child, start, ctx, [&](SolutionSequence s) {
      (s.failed() ? failures : solutions).push_back(std::move(s));
      return true;
    });
  }
  sortByCost(solutions);
  Output out(*this, sink);
  for (SolutionSequence& s : failures) {
    if (!out.push(std::move(s))) break;
  }
  for (SolutionSequence& s : solutions) {
    if (!out.push(std::move(s))) break;
  }
  return !out.consumerStopped();
}

// --- Fallbacks -------------------------------------------------------------------------------

void Fallbacks::validate(std::vector<std::string>& errors) const {
  Container::validate(errors);
  validateSameStart(errors);
}

bool Fallbacks::run(const InterfaceState* start, RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  std::vector<SolutionSequence> failures;
  for (const auto& child : children_) {
    if (!mayCompute(ctx)) break;
    bool succeeded = false;
    runChild(*child, start, ctx, [&](SolutionSequence s) {
      if (s.failed()) {
        failures.push_back(std::move(s));
        return true;
      }
      succeeded = true;
      return out.push(std::move(s));
    });
    if (succeeded) return !out.consumerStopped();
  }
  for (SolutionSequence& f : failures) {
    if (!out.push(std::move(f))) break;
  }
  return !out.consumerStopped();
}

}  // namespace graspsim::planner::task
