// What the runner tells the plugin loader while a plugin's code runs: the line that a crash
// (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT) writes to stderr before the process dies of it, and
// that a batch worker writes when the batch finds it hung.
#pragma once

#include <array>
#include <csignal>
#include <string>

namespace graspsim::extensions {

inline constexpr std::array<int, 5> kCrashSignals{SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

// For its life, graspsim's handlers of kCrashSignals are installed (the previous ones saved and
// restored when the outermost ends; nested ones cost nothing): a crash writes the running
// plugin's line, if any, then the process dies of its signal. Held around many calls into a
// plugin (an observer's, every control step of a stage) so that each call costs no system call.
class CrashHandlers {
 public:
  CrashHandlers();
  ~CrashHandlers();
  CrashHandlers(const CrashHandlers&) = delete;
  CrashHandlers& operator=(const CrashHandlers&) = delete;

 private:
  bool outermost_;
  std::array<struct sigaction, kCrashSignals.size()> saved_{};
};

// For its life, a crash names `origin` (the plugin's file) and `what` ("grasp generator
// 'rerank'"): "graspsim: crashed in plugin FILE (WHAT)", then the process dies of its signal.
// The handlers are set for the call, not once at load: what graspsim loads later (the
// renderer's LLVM) sets its own.
class RunningPluginCode {
 public:
  RunningPluginCode(const std::string& what, const std::string& origin);
  ~RunningPluginCode();
  RunningPluginCode(const RunningPluginCode&) = delete;
  RunningPluginCode& operator=(const RunningPluginCode&) = delete;

 private:
  std::string line_;
  const char* previous_;
  CrashHandlers handlers_;
};

// From now on `signal` ends the process by SIGKILL, after the line "graspsim: hung in plugin
// FILE (WHAT)" on stderr when a plugin's code is running: what a batch sends a worker past its
// timeout (batch/job_line.h: kHungSignal).
void nameHungPluginOn(int signal);

}  // namespace graspsim::extensions
