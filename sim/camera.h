// Offscreen RGB-D rendering with OSMesa (software OpenGL: no X, no GPU) and MuJoCo's renderer.
//
//   Renderer renderer(scene);                        // one per thread; owns the GL context
//   RgbdFrame f = renderer.capture(world, 0, &rng);   // scene camera 0, noise from rng
//
// Depth is metric (metres along the optical axis, 0 = no return), linearised from the OpenGL
// depth buffer with the camera's own near/far planes; rows are in image order (row 0 on top).
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "common/pinhole_intrinsics.h"
#include "sim/scene.h"

namespace graspsim::sim {

struct RgbdFrame {
  common::PinholeIntrinsics intrinsics;
  std::vector<uint8_t> rgb;    // height x width x 3, row-major, row 0 on top
  std::vector<float> depth;    // height x width, metres along the optical axis, 0 = no return
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // optical frame in the world
  double sim_time = 0.0;       // s
  // height x width, 1 where the pixel shows a geom of the robot: MuJoCo's segmentation render
  // of the same view, so it is exact for any geometry (meshes too). The self filter drops these.
  std::vector<uint8_t> robot_mask;
};

// A view for pictures (replay videos, keyframes), not for perception: scene camera `camera`
// (index into the instance's cameras), or with camera = -1 a free camera that looks at `lookat`
// from `distance` m, turned `azimuth` and `elevation` degrees.
struct ViewCamera {
  int camera = -1;
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  double distance = 2.0, azimuth = 135.0, elevation = -25.0;
  bool shadows = true;
};

class Renderer {
 public:
  // Frames of up to min_width x min_height (for renderColour), beyond the scene cameras' own
  // sizes, need a larger offscreen buffer than the model asks for. shadow_size > 0 replaces the
  // model's shadow map size (pictures rendered by the CPU are cheaper with a smaller one).
  explicit Renderer(std::shared_ptr<const Scene> scene, int min_width = 0, int min_height = 0, int shadow_size = 0);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders scene camera `camera` (index into the instance's cameras) of the world's current
  // state: colour, depth, and the robot's pixels (a second, segmentation pass). Applies the
  // camera's noise model when noise_rng is given and the noise is non-zero.
  RgbdFrame capture(const World& world, int camera, std::mt19937_64* noise_rng = nullptr);
  // Same, into an existing frame whose buffers are reused.
  void capture(const World& world, int camera, RgbdFrame& frame, std::mt19937_64* noise_rng);
  // Colour only, width x height, row 0 on top; for pictures of the world's
  // current state (its kinematics computed). Throws std::invalid_argument beyond the buffer.
  void renderColour(const World& world, const ViewCamera& view, int width, int height, std::vector<uint8_t>& rgb);

 private:
  void robotMask(const mjrRect& viewport, std::vector<uint8_t>& mask);
  struct Gl;
  std::shared_ptr<const Scene> scene_;
  std::unique_ptr<Gl> gl_;
};

// Applies depth noise in place: additive Gaussian (sigma, m) on valid pixels, then a dropout
// fraction of pixels set to 0.
void applyDepthNoise(const scenario::CameraNoise& noise, std::vector<float>& depth, std::mt19937_64& rng);

}  // namespace graspsim::sim
