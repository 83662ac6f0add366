// The cameras section: each camera's resolution, field of view, pose, clipping and noise; and
// the perception section (whether the cameras' clouds are fused).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/source_loc.h"

namespace graspsim::scenario {

using common::Distribution;
using common::SourceLoc;

struct CameraNoise {
  double depth_sigma = 0.0;  // std. dev. of additive Gaussian depth noise, m (0: off)
  double dropout = 0.0;      // fraction of pixels whose depth is lost (set to 0), [0, 1)
};

struct CameraSpec {
  std::string name;
  int width = 640, height = 480;
  double fovy_deg = 58.0;                    // vertical field of view
  std::array<Distribution, 3> position;      // world, m
  // Exactly one of look_at / quaternion is set. quaternion (w, x, y, z) is the orientation of
  // the optical frame (x right, y down, z forward) in the world.
  std::optional<std::array<Distribution, 3>> look_at;
  std::optional<Eigen::Quaterniond> quaternion;
  double near = 0.05, far = 5.0;             // clipping planes, m
  bool shadows = false;                      // off by default for perception cameras
  CameraNoise noise;
  SourceLoc loc;
};
// How the episodes perceive (the optional `perception:` section).
struct PerceptionSpec {
  // Every camera captures at each look and perception runs once on their clouds fused in the
  // world frame (each camera's normals oriented toward it, its robot pixels removed); otherwise
  // only the first camera looks.
  bool fuse_cameras = false;
  // The registry's names (include/graspsim/registry.h) of what turns a look into detections and
  // the target's detection into grasp candidates: built-in, or a plugin's loaded with --plugin.
  std::string detector = "ransac";
  SourceLoc detector_loc;
  std::string grasp_generator = "builtin";
  SourceLoc grasp_generator_loc;
  // Or a grasp generator that is a process, in any language (docs/protocol.md):
  //   grasp_generator: {process: [python3, my_grasps.py], timeout_s: 5}
  struct GraspProcess {
    std::vector<std::string> command;  // arguments that are files relative to the scenario: absolute
    std::vector<std::string> files;    // those files: part of the batch's inputs_sha256
    double timeout_s = 5.0;            // per request, and to start
  };
  std::optional<GraspProcess> grasp_process;
};

}  // namespace graspsim::scenario
