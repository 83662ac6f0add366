// What the runner tells the plugin loader while a plugin's code runs: the line that a crash
// (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) writes to stderr before the process dies of it.
#pragma once

#include <array>
#include <csignal>
#include <string>

namespace graspsim::extensions {

inline constexpr std::array<int, 5> kCrashSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// For its life, a crash names `origin` (the plugin's file) and `what` ("grasp generator
// 'rerank'"), then the process dies of its signal.
class RunningPluginCode {
 public:
  RunningPluginCode(const std::string& what, const std::string& origin);
  ~RunningPluginCode();
  RunningPluginCode(const RunningPluginCode&) = delete;
  RunningPluginCode& operator=(const RunningPluginCode&) = delete;

 private:
  std::string line_;
  const char* previous_;
  std::array<struct sigaction, kCrashSignals.size()> saved_{};
};

}  // namespace graspsim::extensions
