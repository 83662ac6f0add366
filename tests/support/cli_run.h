// The graspsim program as a CLI test runs it (GRASPSIM_BINARY, which graspsim_runs_cli defines):
// how it ended and everything it printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace graspsim::testing {

struct CliRun {
  int status = -1;     // as waitpid gives it
  std::string output;  // stdout and stderr
  int exitCode() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; }
};

// `graspsim ARGS` through the shell.
inline CliRun runCli(const std::string& args) {
  const std::string cmd = std::string(GRASPSIM_BINARY) + " " + args + " 2>&1";
  CliRun r;
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (pipe != nullptr && fgets(buf, sizeof buf, pipe) != nullptr) r.output += buf;
  r.status = pipe != nullptr ? pclose(pipe) : -1;
  return r;
}

}  // namespace graspsim::testing
