// The scenario file's root: its sections in order (scenario/parse_sections.h), the file's limits.
#include "scenario/scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenario/parse_sections.h"

namespace graspsim::scenario {

ScenarioError::ScenarioError(std::vector<std::string> errors)
    : std::runtime_error(common::yaml::join(errors, "\n")), errors_(std::move(errors)) {}

namespace {

using namespace common::yaml;

// The seed is a full uint64, beyond the int64 range of Parser::integer.
std::optional<uint64_t> parseSeed(Parser& p, const YAML::Node& n) {
  if (n.IsScalar() && n.Tag() != "!") {
    const std::string& text = n.Scalar();
    uint64_t v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec == std::errc() && end == text.data() + text.size()) return v;
  }
  p.error(n.Mark(), "'seed' must be a non-negative integer, got " + describe(n));
  return std::nullopt;
}

// grasp_generator: {process: [PROGRAM, ARGS...], timeout_s: T}. An argument that names a file
// relative to the scenario's folder becomes its absolute path (and is hashed with the inputs); a
// program with a '/' is relative to that folder too, one without is looked up in PATH.
std::optional<PerceptionSpec::GraspProcess> parseGraspProcess(Parser& p, const YAML::Node& n) {
  namespace fs = std::filesystem;
  Fields f(p, n, "perception.grasp_generator");
  if (!f.isMap() || !f.allowOnly({"process", "timeout_s"})) return std::nullopt;
  PerceptionSpec::GraspProcess out;
  const std::optional<YAML::Node> command = f.get("process", kRequired);
  if (!command) return std::nullopt;
  if (!command->IsSequence() || command->size() == 0 || command->size() > 64) {
    p.error(command->Mark(), "'perception.grasp_generator.process' must be a list of 1 to 64 words (the program "
                             "and its arguments), got " + describe(*command));
    return std::nullopt;
  }
  const fs::path folder = fs::absolute(fs::path(p.file()).parent_path());
  for (std::size_t i = 0; i < command->size(); ++i) {
    const std::optional<std::string> word =
        p.text((*command)[i], "perception.grasp_generator.process[" + std::to_string(i) + "]");
    if (!word) return std::nullopt;
    std::error_code ec;
    const fs::path there = (folder / *word).lexically_normal();
    const bool is_file = fs::path(*word).is_relative() && fs::is_regular_file(there, ec);
    if (is_file && (i > 0 || word->find('/') != std::string::npos)) {
      out.command.push_back(there.string());
      out.files.push_back(there.string());
    } else {
      out.command.push_back(*word);
      if (fs::path(*word).is_absolute() && fs::is_regular_file(*word, ec)) out.files.push_back(*word);
    }
  }
  constexpr common::Range kTimeout{0.0, 600.0, true, false};  // s
  assign(out.timeout_s, f.number("timeout_s", kTimeout));
  return out;
}

// `observers: [NAME, ...]`: each once; whether something registered them is the runner's check.
void parseObservers(Parser& p, const YAML::Node& n, std::vector<ObserverSpec>& out) {
  constexpr std::size_t kMaxObservers = 16;
  if (!n.IsSequence() || n.size() == 0 || n.size() > kMaxObservers) {
    p.error(n.Mark(), "'observers' must be a list of 1 to " + std::to_string(kMaxObservers) + " observer names, got " +
                          (n.IsSequence() ? std::to_string(n.size()) + " elements" : describe(n)));
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::optional<std::string> name = p.name(n[i], "observers[" + std::to_string(i) + "]");
    if (!name) continue;
    const bool repeated = std::any_of(out.begin(), out.end(), [&](const ObserverSpec& o) { return o.name == *name; });
    if (repeated) {
      p.error(n[i].Mark(), "'observers[" + std::to_string(i) + "]': the observer '" + *name + "' is named twice");
      continue;
    }
    out.push_back({*name, p.loc(n[i].Mark())});
  }
}

void parseRoot(Parser& p, const YAML::Node& root, Scenario& s) {
  Fields f(p, root, "");
  if (!f.isMap()) return;
  f.allowOnly({"name", "seed", "robot", "gripper", "table", "objects", "cameras", "perception", "task",
               "success", "budgets", "observers"});
  s.name = std::filesystem::path(p.file()).stem().string();
  assign(s.name, f.name("name"));
  if (const auto n = f.get("seed")) assign(s.seed, parseSeed(p, *n));
  const size_t errors_before_robot = p.errorCount();
  bool robot_ok = false;
  if (const auto n = f.get("robot", kRequired)) {
    parseRobot(p, *n, s.robot);
    robot_ok = p.errorCount() == errors_before_robot;
  }
  if (const auto n = f.get("gripper")) parseGripper(p, *n, s.gripper);
  bool table_ok = false;
  if (const auto n = f.get("table", kRequired)) table_ok = parseTable(p, *n, s.table);
  if (table_ok && robot_ok) checkBaseAboveTable(p, s.robot, s.table);
  if (const auto n = f.get("objects", kRequired)) {
    parseObjects(p, *n, table_ok ? &s.table : nullptr, s.objects);
  }
  if (const auto n = f.get("cameras")) parseCameras(p, *n, s.cameras);
  if (const auto n = f.get("perception")) {
    Fields pf(p, *n, "perception");
    if (pf.isMap()) {
      pf.allowOnly({"fuse_cameras", "detector", "grasp_generator"});
      assign(s.perception.fuse_cameras, pf.boolean("fuse_cameras"));
      if (const auto d = pf.get("detector")) s.perception.detector_loc = p.loc(d->Mark());
      assign(s.perception.detector, pf.name("detector"));
      if (const auto g = pf.get("grasp_generator")) {
        s.perception.grasp_generator_loc = p.loc(g->Mark());
        if (g->IsMap()) {
          s.perception.grasp_process = parseGraspProcess(p, *g);
        } else {
          assign(s.perception.grasp_generator, pf.name("grasp_generator"));
        }
      }
    }
  }
  const size_t errors_before_task = p.errorCount();
  const std::optional<YAML::Node> task = f.get("task", kRequired);
  if (task) parseTask(p, *task, s.objects, table_ok ? &s.table : nullptr, s.robot.names.joints.size(), s.task);
  const std::optional<YAML::Node> success = f.get("success");
  if (success) parseSuccess(p, *success, s.success);
  if (task && p.errorCount() == errors_before_task) {
    checkLiftReachable(p, &*task, success ? &*success : nullptr, s.task, s.success);
  }
  if (const auto n = f.get("budgets")) parseBudgets(p, *n, s.budgets);
  if (const auto n = f.get("observers")) parseObservers(p, *n, s.observers);
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& file_name) {
  Parser p(file_name, yaml_text);
  Scenario s;
  s.file = file_name;
  try {
    parseRoot(p, common::yaml::loadOneDocument(yaml_text), s);
  } catch (const YAML::ParserException& e) {
    p.error(e.mark, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    // Safety net: every conversion above is checked, but bad input must never escape as a crash.
    p.error(e.mark, "cannot read the scenario: " + e.msg);
  }
  if (p.errorCount() > 0) throw ScenarioError(p.sortedErrors());
  s.warnings = p.warnings();
  return s;
}

Scenario loadScenario(const std::string& path) {
  constexpr std::uintmax_t kMaxScenarioBytes = 16 << 20;  // scenarios are a few kB
  std::error_code ec;
  // Checked before opening: opening a FIFO without a writer would block.
  if (!std::filesystem::exists(path, ec)) throw ScenarioError({path + ": error: no such scenario file"});
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw ScenarioError({path + ": error: not a regular file (a directory, FIFO or device)"});
  }
  if (std::filesystem::file_size(path, ec) > kMaxScenarioBytes) {
    throw ScenarioError({path + ": error: more than 16 MB; a scenario is a few kB of YAML"});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError({path + ": error: cannot read the scenario file"});
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError({path + ": error: cannot read the scenario file"});
  return parseScenario(text.str(), path);
}


}  // namespace graspsim::scenario
