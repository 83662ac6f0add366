// The public API's errors (include/graspsim/errors.h): here, below the registry and the plugin
// loader that throw them.
#include <graspsim/errors.h>

namespace graspsim {

namespace {

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

}  // namespace

InputError::InputError(std::vector<std::string> errors)
    : std::runtime_error(joined(errors)), errors_(std::move(errors)) {}

}  // namespace graspsim
