// The errors of graspsim's public API.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace graspsim {

// Bad input: a scenario that does not validate, a scene that cannot be drawn or compiled, a
// task that cannot be built. what() is every error, one "file:line:column: error: ..." a line.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> errors);
  const std::vector<std::string>& errors() const { return errors_; }

 private:
  std::vector<std::string> errors_;
};

}  // namespace graspsim
