// Where a value came from in its file, and a scalar drawn per episode: what the YAML layer
// (common/yaml_diagnostics) and every section of the scenario format speak in.
#pragma once

#include <random>
#include <string>

namespace graspsim::common {

// Where a value came from in its file (1-based line and column), for diagnostics.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:column"
};

// A scalar that is either fixed or drawn once per episode.
//   YAML: 0.03 | {uniform: [lo, hi]} | {normal: [mean, sigma]}
struct Distribution {
  enum class Kind { kFixed, kUniform, kNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  // fixed value | lo | mean
  double b = 0.0;  // (unused)    | hi | sigma
  SourceLoc loc;

  static Distribution fixed(double v) { return {Kind::kFixed, v, 0.0, {}}; }
  double sample(std::mt19937_64& rng) const;
  // Bounds of the support used by validation; a normal's is mean +- 3 sigma.
  double lo() const;
  double hi() const;
};

}  // namespace graspsim::common
