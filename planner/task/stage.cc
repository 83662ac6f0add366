#include "planner/task/stage.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace graspsim::planner::task {

const char* toString(StageKind kind) {
  switch (kind) {
    case StageKind::kGenerator: return "Generator";
    case StageKind::kPropagatingForward: return "PropagatingForward";
    case StageKind::kPropagatingBackward: return "PropagatingBackward";
    case StageKind::kConnecting: return "Connecting";
    case StageKind::kSerialContainer: return "SerialContainer";
    case StageKind::kAlternatives: return "Alternatives";
    case StageKind::kFallbacks: return "Fallbacks";
  }
  return "unknown";
}

const char* toString(StageStatus status) {
  switch (status) {
    case StageStatus::kNotRun: return "not_run";
    case StageStatus::kSucceeded: return "succeeded";
    case StageStatus::kFailed: return "failed";
    case StageStatus::kTimedOut: return "timed_out";
  }
  return "unknown";
}

StageStatus Stage::status() const {
  if (timed_out_) return StageStatus::kTimedOut;
  if (solutions_ > 0) return StageStatus::kSucceeded;
  if (calls_ == 0) return StageStatus::kNotRun;
  return StageStatus::kFailed;
}

StageReport Stage::report() const {
  StageReport r;
  r.name = name_;
  r.kind = kind();
  r.type = toString(kind());
  r.status = toString(status());
  r.solutions = solutions_;
  r.failures = failures_;
  r.time_ms = std::chrono::duration<double, std::milli>(elapsed()).count();
  r.min_cost = min_cost_;
  r.max_cost = max_cost_;
  r.comments = comments_;
  return r;
}

void Stage::reset() {
  calls_ = 0;
  elapsed_ = {};
  timed_out_ = false;
  solutions_ = 0;
  failures_ = 0;
  min_cost_.reset();
  max_cost_.reset();
  comments_.clear();
}

bool Stage::mayCompute(RunContext& ctx) {
  const bool task_expired = Clock::now() >= ctx.deadline;
  const bool stage_expired = timeout_ && elapsed() >= *timeout_;
  if (task_expired || stage_expired) {
    timed_out_ = true;
    ctx.timed_out = true;
    return false;
  }
  return solutions_ < max_solutions_;
}

bool Stage::Output::push(SolutionSequence solution) {
  Stage& s = stage_;
  const bool success = !solution.failed();
  if (success) {
    ++s.solutions_;
    s.min_cost_ = std::min(s.min_cost_.value_or(solution.cost), solution.cost);
    s.max_cost_ = std::max(s.max_cost_.value_or(solution.cost), solution.cost);
  } else {
    ++s.failures_;
    if (s.comments_.size() < kMaxComments) s.comments_.push_back(solution.comment);
  }
  if (!sink_(std::move(solution))) {
    consumer_stopped_ = true;
    return false;
  }
  return !success || s.solutions_ < s.max_solutions_;
}

SubTrajectory Stage::threwFailure(const std::exception& e) {
  std::string comment = "threw: ";
  comment += e.what();
  return SubTrajectory::failure(std::move(comment));
}

SolutionSequence Stage::wrap(SubTrajectory step) const {
  if (std::isnan(step.cost)) step = SubTrajectory::failure("returned a NaN cost");
  step.stage = name_;
  step.stage_path = path();
  SolutionSequence sequence;
  sequence.cost = step.cost;
  if (step.failed()) {
    sequence.comment = name_;
    sequence.comment += ": ";
    sequence.comment += step.comment;
  }
  sequence.steps.push_back(std::move(step));
  return sequence;
}

void Generator::reset() {
  Stage::reset();
  restart();
}

bool Generator::run(const InterfaceState*, RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  while (mayCompute(ctx)) {
    std::optional<SubTrajectory> spawned;
    try {
      spawned = timed([&] { return spawn(); });
    } catch (const std::exception& e) {
      // A generator that threw is in no state to continue.
      out.push(wrap(threwFailure(e)));
      break;
    }
    if (!spawned) break;
    spawned->start = spawned->end;
    if (!out.push(wrap(std::move(*spawned)))) break;
  }
  return !out.consumerStopped();
}

bool PropagatingForward::run(const InterfaceState* start, RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  if (!mayCompute(ctx)) return true;
  std::vector<SubTrajectory> results;
  try {
    results = timed([&] { return propagate(*start); });
  } catch (const std::exception& e) {
    results = {threwFailure(e)};
  }
  if (results.empty()) results.push_back(SubTrajectory::failure("produced no solution"));
  for (SubTrajectory& result : results) {
    result.start = *start;
    if (!out.push(wrap(std::move(result)))) break;
  }
  return !out.consumerStopped();
}

bool PropagatingBackward::run(const InterfaceState*, RunContext&, const Sink&) {
  throw std::logic_error("planner/task/stage.cc: PropagatingBackward stage '" + name() +
                         "' run outside a SerialContainer");
}

bool PropagatingBackward::runBackward(const InterfaceState& end, RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  if (!mayCompute(ctx)) return true;
  std::vector<SubTrajectory> results;
  try {
    results = timed([&] { return propagate(end); });
  } catch (const std::exception& e) {
    results = {threwFailure(e)};
  }
  if (results.empty()) results.push_back(SubTrajectory::failure("produced no solution"));
  for (SubTrajectory& result : results) {
    result.end = end;
    if (!out.push(wrap(std::move(result)))) break;
  }
  return !out.consumerStopped();
}

bool Connecting::run(const InterfaceState*, RunContext&, const Sink&) {
  throw std::logic_error("planner/task/stage.cc: Connecting stage '" + name() +
                         "' run outside a SerialContainer");
}

bool Connecting::connectStates(const InterfaceState& from, const InterfaceState& to,
                               RunContext& ctx, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  if (!mayCompute(ctx)) return true;
  SubTrajectory bridge;
  try {
    bridge = timed([&] { return connect(from, to); });
  } catch (const std::exception& e) {
    bridge = threwFailure(e);
  }
  bridge.start = from;
  bridge.end = to;
  out.push(wrap(std::move(bridge)));
  return !out.consumerStopped();
}

bool Connecting::noCompatibleGoal(const InterfaceState& from, const Sink& sink) {
  ++calls_;
  Output out(*this, sink);
  SubTrajectory failure = SubTrajectory::failure("no goal state is compatible with this start");
  failure.start = from;
  failure.end = from;
  out.push(wrap(std::move(failure)));
  return !out.consumerStopped();
}

}  // namespace graspsim::planner::task
