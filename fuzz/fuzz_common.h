// What every fuzz target checks: bad input ends in the reader's own error type (exit 2 in the
// CLI); any other exception would reach the CLI as an internal error (exit 3), so it aborts
// the run and libFuzzer keeps the input. Crashes, leaks and undefined behaviour are the
// sanitizers' to find.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace graspsim::fuzz {

[[noreturn]] inline void unexpected(const std::exception& e) {
  std::fprintf(stderr, "fuzz: an exception that is not a bad-input error: %s\n", e.what());
  std::abort();
}

}  // namespace graspsim::fuzz
