// InterfaceState: what the world looks like between two stages of a task.
#pragma once

#include <any>
#include <utility>

namespace graspsim::planner::task {

// A snapshot handed from one stage to the next: the planning scene and the robot state at that
// point of the task. The core never looks inside, so it stays independent of robots: robot
// stages store their own snapshot type (arm joint vector, gripper width, attached object index,
// allowed collisions, ...) and read it back with get<T>(). Copying an InterfaceState copies the
// payload; store a std::shared_ptr<const Snapshot> when snapshots are large.
class InterfaceState {
 public:
  InterfaceState() = default;
  template <class Payload>
  explicit InterfaceState(Payload payload) : payload_(std::move(payload)) {}

  bool empty() const { return !payload_.has_value(); }
  // Throws std::bad_any_cast when the payload is not a Payload.
  template <class Payload>
  const Payload& get() const {
    return std::any_cast<const Payload&>(payload_);
  }
  // nullptr when the payload is not a Payload.
  template <class Payload>
  const Payload* tryGet() const {
    return std::any_cast<Payload>(&payload_);
  }

 private:
  std::any payload_;
};

}  // namespace graspsim::planner::task
