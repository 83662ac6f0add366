// Every test binary fails a test on any MuJoCo warning it did not announce (tests/test_main.cc).
#pragma once

namespace graspsim::testing {

// While alive, MuJoCo warnings are expected: counted, not failures.
class ExpectMujocoWarnings {
 public:
  ExpectMujocoWarnings();
  ~ExpectMujocoWarnings();
  ExpectMujocoWarnings(const ExpectMujocoWarnings&) = delete;
  ExpectMujocoWarnings& operator=(const ExpectMujocoWarnings&) = delete;
  int count() const;  // warnings seen since construction
};

}  // namespace graspsim::testing
