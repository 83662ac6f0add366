// The cameras section: resolution, field of view, pose (look_at or quaternion), clipping, noise.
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

void parseCameraNoise(Parser& p, const YAML::Node& n, const std::string& path, CameraNoise& noise) {
  Fields f(p, n, path);
  if (!f.isMap()) return;
  f.allowOnly({"depth_sigma", "dropout"});
  assign(noise.depth_sigma, f.number("depth_sigma", kNonNegative));
  assign(noise.dropout, f.number("dropout", kFraction));
}

void parseQuaternion(Parser& p, Fields& f, CameraSpec& c) {
  const auto q = f.numbers<4>("quaternion");
  if (!q) return;
  const Eigen::Quaterniond quat((*q)[0], (*q)[1], (*q)[2], (*q)[3]);
  if (quat.norm() < 1e-9) {
    p.error(f.get("quaternion")->Mark(),
            keyName(f.path("quaternion")) + " must have a non-zero norm");
    return;
  }
  c.quaternion = quat.normalized();
}

// A look-at point that can coincide with the camera gives no viewing direction.
void checkLookAtApart(Parser& p, Fields& f, const CameraSpec& c) {
  bool can_coincide = true;
  for (size_t i = 0; i < 3; ++i) {
    const Distribution& a = c.position[i];
    const Distribution& b = (*c.look_at)[i];
    can_coincide = can_coincide && a.lo() <= b.hi() && b.lo() <= a.hi();
  }
  if (can_coincide) {
    p.error(f.get("look_at")->Mark(),
            keyName(f.path("look_at")) + " can coincide with the camera position");
  }
}

void parseCameraOrientation(Parser& p, Fields& f, CameraSpec& c, bool position_ok) {
  const bool has_look_at = f.get("look_at").has_value();
  const bool has_quaternion = f.get("quaternion").has_value();
  if (has_look_at == has_quaternion) {
    p.error(f.node().Mark(), f.where() + " must give exactly one of look_at, quaternion; got " +
                                 (has_look_at ? "both" : "neither"));
    return;
  }
  if (has_quaternion) return parseQuaternion(p, f, c);
  c.look_at = f.distributions<3>("look_at");
  if (c.look_at && position_ok) checkLookAtApart(p, f, c);
}

void checkClippingPlanes(Parser& p, Fields& f, const CameraSpec& c) {
  if (c.near < c.far) return;
  const YAML::Mark at = (f.get("far") ? f.get("far") : f.get("near"))->Mark();
  p.error(at, keyName(f.path("far")) + " must be greater than near, got near " + fmtNumber(c.near) +
                  " and far " + fmtNumber(c.far));
}

void parseCamera(Parser& p, const YAML::Node& n, const std::string& path, CameraSpec& c) {
  Fields f(p, n, path);
  if (!f.isMap()) return;
  f.allowOnly({"name", "resolution", "fovy_deg", "position", "look_at", "quaternion", "near", "far",
               "shadows", "noise"});
  c.loc = p.loc(n.Mark());
  assign(c.name, f.name("name", kRequired));
  if (const auto res = f.integers<2>("resolution", kPixels, kRequired)) {
    c.width = static_cast<int>((*res)[0]);
    c.height = static_cast<int>((*res)[1]);
  }
  assign(c.fovy_deg, f.number("fovy_deg", kFieldOfView, kRequired));
  const auto position = f.distributions<3>("position", kWorldCoordinate, kRequired);
  assign(c.position, position);
  parseCameraOrientation(p, f, c, position.has_value());
  const auto near = f.number("near", kPositive);
  const auto far = f.number("far", kPositive);
  assign(c.near, near);
  assign(c.far, far);
  // Compare only values that parsed; a bad one has its own message.
  const bool near_ok = near || !f.get("near"), far_ok = far || !f.get("far");
  if (near_ok && far_ok) checkClippingPlanes(p, f, c);
  assign(c.shadows, f.boolean("shadows"));
  if (const auto noise = f.get("noise")) parseCameraNoise(p, *noise, f.path("noise"), c.noise);
}

}  // namespace

void parseCameras(Parser& p, const YAML::Node& n, std::vector<CameraSpec>& cameras) {
  if (!n.IsSequence()) {
    p.error(n.Mark(), "'cameras' must be a list of cameras, got " + describe(n));
    return;
  }
  std::vector<std::string> names;
  for (const YAML::Node& element : n) {
    const std::string path = "cameras[" + std::to_string(cameras.size()) + "]";
    CameraSpec& c = cameras.emplace_back();
    parseCamera(p, element, path, c);
    if (!c.name.empty()) {
      checkUniqueName(p, element["name"], "cameras", cameras.size() - 1, c.name, names);
    }
  }
}

}  // namespace graspsim::scenario
