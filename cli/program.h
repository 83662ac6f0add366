// The graspsim program (cli/program.cc): `graspsim SUBCOMMAND ...`, its exit code.
#pragma once

namespace graspsim::cli {

int runProgram(int argc, char** argv);

}  // namespace graspsim::cli
