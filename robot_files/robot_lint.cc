#include "robot_files/robot_lint.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <sstream>

#include "robot_files/robot_file.h"

namespace graspsim::robot_files {
namespace {

// An MJCF: prepared as the scene would (keywords, includes), then compiled alone by MuJoCo.
void lintMjcf(const std::string& path, std::vector<LintFinding>& findings) {
  scenario::RobotSpec robot;
  robot.model = path;
  try {
    const RobotFile prepared = prepareRobotFile(robot);
    for (const std::string& note : prepared.notes) findings.push_back({LintFinding::Severity::kWarning, "", 0, note});
    std::string error;
    if (mjModel* m = compileRobotAlone(prepared, error)) {
      mj_deleteModel(m);
    } else {
      findings.push_back({LintFinding::Severity::kError, path, 0, "MuJoCo 2.2 does not compile it: " + error});
    }
  } catch (const RobotFileError& e) {
    std::istringstream lines(e.what());
    for (std::string line; std::getline(lines, line);) findings.push_back({LintFinding::Severity::kError, "", 0, line});
  }
}

}  // namespace

LintReport lintRobotFile(const std::string& path, const LintOptions& options) {
  LintReport report = lintUrdf(path, options);
  if (report.readable && report.kind == "MJCF") {
    lintMjcf(path, report.findings);
    std::stable_sort(report.findings.begin(), report.findings.end(),
                     [](const LintFinding& a, const LintFinding& b) { return a.line < b.line; });
  }
  return report;
}

}  // namespace graspsim::robot_files
