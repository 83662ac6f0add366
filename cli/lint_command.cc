#include "cli/lint_command.h"

#include <iostream>

#include "cli/errors.h"
#include "robot_files/robot_lint.h"

namespace graspsim::cli {

CLI::App* addLintCommand(CLI::App& app, LintArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("lint",
                         "Check a robot description (URDF or MJCF) for the known traps, each at its line:\n"
                         "inertials, limits, efforts, collision against visual geometry, mesh files, mimic\n"
                         "joints, non-URDF attributes, the link tree; for MJCF keywords newer than MuJoCo 2.2\n"
                         "and MuJoCo's own compile. Exit code: 0 no errors (warnings allowed), 1 errors,\n"
                         "2 the file is unreadable.");
  cmd->add_option("file", args.file, "ROBOT.urdf or ROBOT.xml")->required();
  cmd->add_option("--package", args.packages,
                  "NAME=DIR: where package://NAME/ points (default: an ancestor folder named NAME)");
  return cmd;
}

int lintCommand(const LintArgs& args) {
  robot_files::LintOptions options;
  for (const std::string& p : args.packages) {
    const size_t eq = p.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == p.size()) {
      std::cerr << "graspsim lint: error: --package takes NAME=DIR, got '" << p << "'\n";
      return kExitBadInput;
    }
    options.packages[p.substr(0, eq)] = p.substr(eq + 1);
  }
  const robot_files::LintReport report = robot_files::lintRobotFile(args.file, options);
  for (const robot_files::LintFinding& f : report.findings) std::cout << f.str() << "\n";
  if (!report.readable) return kExitBadInput;
  const int errors = report.errors();
  const int warnings = static_cast<int>(report.findings.size()) - errors;
  std::cout << args.file << ": " << report.kind << ", " << errors << " error" << (errors == 1 ? "" : "s") << ", "
            << warnings << " warning" << (warnings == 1 ? "" : "s") << "\n";
  return errors > 0 ? kExitFailed : kExitSuccess;
}

}  // namespace graspsim::cli
