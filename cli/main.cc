// graspsim: the program is libgraspsim's (cli/program.cc), so that plugins and the program share
// one copy of everything.
#include "cli/program.h"

int main(int argc, char** argv) { return graspsim::cli::runProgram(argc, argv); }
