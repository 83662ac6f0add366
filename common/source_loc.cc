#include "common/source_loc.h"

namespace graspsim::common {

std::string SourceLoc::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

double Distribution::sample(std::mt19937_64& rng) const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform: return std::uniform_real_distribution<double>(a, b)(rng);
    case Kind::kNormal: return std::normal_distribution<double>(a, b)(rng);
  }
  return a;
}

double Distribution::lo() const {
  return kind == Kind::kFixed ? a : kind == Kind::kUniform ? a : a - 3.0 * b;
}
double Distribution::hi() const {
  return kind == Kind::kFixed ? a : kind == Kind::kUniform ? b : a + 3.0 * b;
}

}  // namespace graspsim::common
