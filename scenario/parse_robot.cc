// The robot and gripper sections: the model file, its names, packages, base, home, gains.
#include "scenario/parse_sections.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace graspsim::scenario {

using namespace common::yaml;
using namespace common;  // the value ranges

namespace {

void parseModelPath(Parser& p, Fields& f, RobotSpec& robot) {
  namespace fs = std::filesystem;
  const std::optional<std::string> model = f.text("model", kRequired);
  if (!model) return;
  fs::path path(*model);
  if (path.is_relative()) path = fs::path(p.file()).parent_path() / path;
  std::error_code ec;
  path = fs::absolute(path, ec).lexically_normal();
  if (ec || !fs::is_regular_file(path, ec)) {
    p.error(f.get("model")->Mark(),
            "'robot.model': model file '" + path.string() + "' does not exist");
    return;
  }
  robot.model = path.string();
}

// A name of the model at key (a string), remembered with its place.
void parseModelName(Parser& p, Fields& f, std::string_view key, std::string& out, RobotNames& names) {
  if (const std::optional<std::string> v = f.text(key)) {
    out = *v;
    names.locs[f.path(key)] = p.loc(f.get(key)->Mark());
  }
}

// robot.names.joints / actuators: one name per arm joint. A list given but invalid leaves `out`
// empty (not the default): the arm's joint count is then unknown, and the checks of the lists
// that follow it (actuators, home, gains, stage joints) are skipped rather than made against the
// bundled arm's six.
void parseArmNames(Parser& p, Fields& f, std::string_view key, std::vector<std::string>& out, RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  const auto parsed = p.sequence(*n, path, "names", kMinArmDof, kMaxArmDof,
                                 [&](const YAML::Node& e, const std::string& ep) { return p.text(e, ep); });
  if (!parsed) {
    out.clear();
    return;
  }
  out = *parsed;
  for (size_t i = 0; i < out.size(); ++i) names.locs[path + "[" + std::to_string(i) + "]"] = p.loc((*n)[i].Mark());
}

template <size_t N>

void parseModelNames(Parser& p, Fields& f, std::string_view key, std::array<std::string, N>& out,
                     RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  const auto parsed = p.elements<N>(*n, path, "names", [&](const YAML::Node& e, const std::string& ep) {
    return p.text(e, ep);
  });
  if (!parsed) return;
  for (size_t i = 0; i < N; ++i) {
    out[i] = (*parsed)[i];
    names.locs[path + "[" + std::to_string(i) + "]"] = p.loc((*n)[i].Mark());
  }
}

// flange / tcp: a site name, or {body: NAME, offset: [x, y, z]}.
void parseFrame(Parser& p, Fields& f, std::string_view key, RobotFrame& out, RobotNames& names) {
  const std::optional<YAML::Node> n = f.get(key);
  if (!n) return;
  const std::string path = f.path(key);
  names.locs[path] = p.loc(n->Mark());
  if (!n->IsMap()) {
    if (const std::optional<std::string> site = p.text(*n, path)) out = RobotFrame{*site, "", Eigen::Vector3d::Zero()};
    return;
  }
  Fields frame(p, *n, path);
  frame.allowOnly({"body", "offset"});
  const std::optional<std::string> body = frame.text("body", kRequired);
  const auto offset = frame.numbers<3>("offset", kFrameOffset);
  if (body)
    out = RobotFrame{"", *body,
                     offset ? Eigen::Vector3d((*offset)[0], (*offset)[1], (*offset)[2]) : Eigen::Vector3d::Zero()};
}

void parseRobotNames(Parser& p, const YAML::Node& n, RobotNames& names) {
  Fields f(p, n, "robot.names");
  if (!f.isMap()) return;
  f.allowOnly({"joints", "actuators", "base", "flange", "tcp", "gripper"});
  parseArmNames(p, f, "joints", names.joints, names);
  parseArmNames(p, f, "actuators", names.actuators, names);
  const size_t joints = names.joints.size(), actuators = names.actuators.size();
  if (joints != 0 && actuators != 0 && joints != actuators) {
    if (f.get("actuators")) {
      p.error(f.get("actuators")->Mark(), "'robot.names.actuators' must name one actuator per arm joint: " +
                                              std::to_string(actuators) + " actuators for the " +
                                              std::to_string(joints) + " joints of 'robot.names.joints'");
    } else {
      p.error(f.get("joints")->Mark(), "'robot.names.joints' names " + std::to_string(joints) +
                                           " joints: 'robot.names.actuators' must then name their actuators (its "
                                           "default names the bundled arm's " + std::to_string(actuators) + ")");
    }
  }
  parseModelName(p, f, "base", names.base, names);
  parseFrame(p, f, "flange", names.flange, names);
  parseFrame(p, f, "tcp", names.tcp, names);
  if (const std::optional<YAML::Node> g = f.get("gripper")) {
    Fields gripper(p, *g, "robot.names.gripper");
    if (!gripper.isMap()) return;
    gripper.allowOnly({"body", "joints", "bodies", "pads", "actuator"});
    parseModelName(p, gripper, "body", names.gripper_body, names);
    parseModelNames(p, gripper, "joints", names.finger_joints, names);
    parseModelNames(p, gripper, "bodies", names.finger_bodies, names);
    parseModelNames(p, gripper, "pads", names.pads, names);
    parseModelName(p, gripper, "actuator", names.gripper_actuator, names);
  }
}

// robot.packages: {NAME: FOLDER}, each folder relative to the scenario file and existing.
void parsePackages(Parser& p, const YAML::Node& n, std::map<std::string, std::string>& packages) {
  namespace fs = std::filesystem;
  Fields f(p, n, "robot.packages");
  if (!f.isMap()) return;
  for (const auto& kv : n) {
    if (!kv.first.IsScalar()) continue;  // Fields reported it
    const std::string key = kv.first.Scalar();
    const std::optional<std::string> dir = f.text(key);
    if (!dir) continue;
    fs::path path(*dir);
    if (path.is_relative()) path = fs::path(p.file()).parent_path() / path;
    std::error_code ec;
    path = fs::absolute(path, ec).lexically_normal();
    if (ec || !fs::is_directory(path, ec)) {
      p.error(kv.second.Mark(), "'robot.packages." + key + "': folder '" + path.string() + "' does not exist");
      continue;
    }
    packages[key] = path.string();
  }
}

}  // namespace

void parseRobot(Parser& p, const YAML::Node& n, RobotSpec& robot) {
  Fields f(p, n, "robot");
  if (!f.isMap()) return;
  f.allowOnly({"model", "base", "home", "gains", "names", "packages"});
  if (const std::optional<YAML::Node> names = f.get("names")) parseRobotNames(p, *names, robot.names);
  if (const std::optional<YAML::Node> packages = f.get("packages")) parsePackages(p, *packages, robot.packages);
  robot.loc = p.loc(n.Mark());
  parseModelPath(p, f, robot);
  if (const std::optional<YAML::Node> base_node = f.get("base")) {
    Fields base(p, *base_node, "robot.base");
    if (base.isMap()) {
      base.allowOnly({"position", "yaw_deg"});
      if (const auto pos = base.numbers<3>("position", kWorldCoordinate)) {
        robot.base_position = Eigen::Vector3d((*pos)[0], (*pos)[1], (*pos)[2]);
      }
      assign(robot.base_yaw_deg, base.number("yaw_deg", kAngleDeg));
    }
  }
  const size_t dof = robot.names.joints.size();
  if (const auto home = f.numberList("home", kMinArmDof, kMaxArmDof, kAnyValue, kRequired)) {
    robot.home = *home;
    if (dof != 0 && home->size() != dof) {
      p.error(f.get("home")->Mark(), "'robot.home' must give one angle per arm joint: " + std::to_string(home->size()) +
                                         " values for the " + std::to_string(dof) + " joints of 'robot.names.joints'");
    }
  }
  if (const std::optional<YAML::Node> gains_node = f.get("gains")) {
    Fields gains(p, *gains_node, "robot.gains");
    if (gains.isMap()) {
      gains.allowOnly({"kp", "kd"});
      const auto kp = gains.numberList("kp", kMinArmDof, kMaxArmDof, kJointStiffness, kRequired);
      const auto kd = gains.numberList("kd", kMinArmDof, kMaxArmDof, kJointDamping, kRequired);
      for (const auto& [key, list] : {std::pair{"kp", kp}, std::pair{"kd", kd}}) {
        if (list && dof != 0 && list->size() != dof) {
          p.error(gains.get(key)->Mark(), "'robot.gains." + std::string(key) + "' must give one gain per arm joint: " +
                                              std::to_string(list->size()) + " values for the " + std::to_string(dof) +
                                              " joints of 'robot.names.joints'");
        }
      }
      if (kp && kd) {
        robot.kp = *kp;
        robot.kd = *kd;
      }
    }
  }
}

void parseGripper(Parser& p, const YAML::Node& n, GripperSpec& gripper) {
  Fields f(p, n, "gripper");
  if (!f.isMap()) return;
  f.allowOnly({"grip_force", "open_force"});
  gripper.loc = p.loc(n.Mark());
  assign(gripper.grip_force, f.number("grip_force", kForce));
  assign(gripper.open_force, f.number("open_force", kForce));
}

}  // namespace graspsim::scenario
