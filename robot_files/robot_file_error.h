// The error of a robot file that cannot be prepared (read, converted, checked): every problem
// found, one a line, each "file:line: error: ...". sim::Scene::compile passes it on as a
// SceneError with the same text.
#pragma once

#include <stdexcept>

namespace graspsim::robot_files {

class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspsim::robot_files
