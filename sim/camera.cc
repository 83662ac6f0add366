#include "sim/camera.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace graspsim::sim {

using scenario::CameraInstance;
using scenario::CameraNoise;
using scenario::SceneInstance;

struct Renderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> window;  // OSMesa's own colour buffer (we draw into MuJoCo's FBO)
  int window_w = 0, window_h = 0;
  mjvScene scene;
  mjvOption option;
  mjrContext context_mjr;
  std::vector<float> depth_raw;  // bottom-up, OpenGL [0, 1]
  std::vector<uint8_t> rgb_raw;  // bottom-up
  std::vector<uint8_t> robot_segment;  // per segmentation colour (scene geom + 1): a robot geom?

  void makeCurrent() {
    if (!OSMesaMakeCurrent(context, window.data(), GL_UNSIGNED_BYTE, window_w, window_h)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
  }
};

Renderer::Renderer(std::shared_ptr<const Scene> scene, int min_width, int min_height, int shadow_size)
    : scene_(std::move(scene)), gl_(new Gl) {
  const mjModel* m = scene_->model();
  gl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (gl_->context == nullptr) throw std::runtime_error("OSMesaCreateContextExt failed");
  gl_->window_w = std::max(m->vis.global.offwidth, min_width);
  gl_->window_h = std::max(m->vis.global.offheight, min_height);
  gl_->window.resize(static_cast<size_t>(gl_->window_w) * gl_->window_h * 4);
  gl_->makeCurrent();
  mjv_defaultScene(&gl_->scene);
  mjv_defaultOption(&gl_->option);
  mjr_defaultContext(&gl_->context_mjr);
  mjv_makeScene(m, &gl_->scene, 2000);
  if (gl_->window_w > m->vis.global.offwidth || gl_->window_h > m->vis.global.offheight ||
      (shadow_size > 0 && shadow_size != m->vis.quality.shadowsize)) {
    // mjr_makeContext sizes its buffers from the model: give it a copy that asks for these.
    mjModel* copy = mj_copyModel(nullptr, m);
    copy->vis.global.offwidth = gl_->window_w;
    copy->vis.global.offheight = gl_->window_h;
    if (shadow_size > 0) copy->vis.quality.shadowsize = shadow_size;
    mjr_makeContext(copy, &gl_->context_mjr, mjFONTSCALE_100);
    mj_deleteModel(copy);
  } else {
    mjr_makeContext(m, &gl_->context_mjr, mjFONTSCALE_100);
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->context_mjr);
  if (gl_->context_mjr.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("MuJoCo offscreen framebuffer unavailable under OSMesa");
  }
  // A perception camera sees geometry only.
  gl_->scene.flags[mjRND_SKYBOX] = 0;
  gl_->scene.flags[mjRND_REFLECTION] = 0;
}

Renderer::~Renderer() {
  if (gl_ && gl_->context != nullptr) {
    gl_->makeCurrent();
    mjr_freeContext(&gl_->context_mjr);
    mjv_freeScene(&gl_->scene);
    OSMesaDestroyContext(gl_->context);
  }
}

RgbdFrame Renderer::capture(const World& world, int camera, std::mt19937_64* noise_rng) {
  RgbdFrame frame;
  capture(world, camera, frame, noise_rng);
  return frame;
}

void Renderer::capture(const World& world, int camera, RgbdFrame& frame, std::mt19937_64* noise_rng) {
  const SceneInstance& inst = scene_->instance();
  if (camera < 0 || camera >= static_cast<int>(inst.cameras.size())) {
    throw std::out_of_range("Renderer::capture: no camera " + std::to_string(camera));
  }
  const CameraInstance& cam = inst.cameras[camera];
  const int W = cam.width, H = cam.height;
  const mjModel* m = scene_->model();
  gl_->makeCurrent();

  mjvCamera view;
  mjv_defaultCamera(&view);
  view.type = mjCAMERA_FIXED;
  view.fixedcamid = scene_->ids().camera[camera];
  // mjv_updateScene only reads the data; MuJoCo's signature is not const-correct.
  mjv_updateScene(m, const_cast<mjData*>(world.data()), &gl_->option, nullptr, &view, mjCAT_ALL,
                  &gl_->scene);
  gl_->scene.flags[mjRND_SHADOW] = cam.shadows ? 1 : 0;
  // This camera's clipping planes, not the model-wide ones; the frustum scales with near.
  for (int e = 0; e < 2; ++e) {
    mjvGLCamera& c = gl_->scene.camera[e];
    const float scale = static_cast<float>(cam.near) / c.frustum_near;
    c.frustum_bottom *= scale;
    c.frustum_top *= scale;
    c.frustum_center *= scale;
    c.frustum_near = static_cast<float>(cam.near);
    c.frustum_far = static_cast<float>(cam.far);
  }
  const mjrRect viewport{0, 0, W, H};
  mjr_render(viewport, &gl_->scene, &gl_->context_mjr);
  const size_t n = static_cast<size_t>(W) * H;
  gl_->rgb_raw.resize(3 * n);
  gl_->depth_raw.resize(n);
  mjr_readPixels(gl_->rgb_raw.data(), gl_->depth_raw.data(), viewport, &gl_->context_mjr);

  frame.intrinsics = common::PinholeIntrinsics::fromFovy(W, H, cam.fovy_deg);
  frame.X_WC = cam.X_WC;
  frame.sim_time = world.data()->time;
  frame.rgb.resize(3 * n);
  frame.depth.resize(n);
  // OpenGL rows are bottom-up; the window-space depth d in [0, 1] maps to the distance along
  // the optical axis as z = n f / (f - d (f - n)). d = 1 is the far plane: no return.
  const double zn = cam.near, zf = cam.far;
  for (int row = 0; row < H; ++row) {
    const size_t src = static_cast<size_t>(H - 1 - row) * W, dst = static_cast<size_t>(row) * W;
    std::memcpy(&frame.rgb[3 * dst], &gl_->rgb_raw[3 * src], 3 * static_cast<size_t>(W));
    for (int u = 0; u < W; ++u) {
      const double d = gl_->depth_raw[src + u];
      frame.depth[dst + u] = d >= 1.0 ? 0.0f : static_cast<float>(zn * zf / (zf - d * (zf - zn)));
    }
  }
  robotMask(viewport, frame.robot_mask);
  if (noise_rng != nullptr && (cam.noise.depth_sigma > 0 || cam.noise.dropout > 0)) {
    applyDepthNoise(cam.noise, frame.depth, *noise_rng);
  }
}

// The scene as mjv_updateScene left it, rendered again with each geom in the colour of its
// index in the scene plus one (mjRND_IDCOLOR; 0 is the background), without lights or shadows.
void Renderer::robotMask(const mjrRect& viewport, std::vector<uint8_t>& mask) {
  mjvScene& scn = gl_->scene;
  std::vector<uint8_t>& robot = gl_->robot_segment;
  robot.assign(static_cast<size_t>(scn.ngeom) + 1, 0);
  for (int i = 0; i < scn.ngeom; ++i) {
    const mjvGeom& g = scn.geoms[i];
    robot[static_cast<size_t>(i) + 1] =
        g.objtype == mjOBJ_GEOM && scene_->isRobotBody(scene_->model()->geom_bodyid[g.objid]) ? 1 : 0;
  }
  const mjtByte segment = scn.flags[mjRND_SEGMENT], idcolor = scn.flags[mjRND_IDCOLOR];
  const mjtByte shadow = scn.flags[mjRND_SHADOW];
  scn.flags[mjRND_SEGMENT] = 1;
  scn.flags[mjRND_IDCOLOR] = 1;
  scn.flags[mjRND_SHADOW] = 0;
  mjr_render(viewport, &scn, &gl_->context_mjr);
  scn.flags[mjRND_SEGMENT] = segment;
  scn.flags[mjRND_IDCOLOR] = idcolor;
  scn.flags[mjRND_SHADOW] = shadow;
  const int W = viewport.width, H = viewport.height;
  const size_t n = static_cast<size_t>(W) * H;
  gl_->rgb_raw.resize(3 * n);
  mjr_readPixels(gl_->rgb_raw.data(), nullptr, viewport, &gl_->context_mjr);
  mask.resize(n);
  for (int row = 0; row < H; ++row) {
    const uint8_t* src = &gl_->rgb_raw[3 * static_cast<size_t>(H - 1 - row) * W];
    uint8_t* dst = &mask[static_cast<size_t>(row) * W];
    for (int u = 0; u < W; ++u) {
      const size_t id = src[3 * u] | (size_t(src[3 * u + 1]) << 8) | (size_t(src[3 * u + 2]) << 16);
      dst[u] = id < robot.size() ? robot[id] : 0;
    }
  }
}

void Renderer::renderColour(const World& world, const ViewCamera& view, int width, int height,
                            std::vector<uint8_t>& rgb) {
  if (width < 1 || height < 1 || width > gl_->window_w || height > gl_->window_h) {
    throw std::invalid_argument("Renderer::renderColour: " + std::to_string(width) + "x" + std::to_string(height) +
                                " is beyond the " + std::to_string(gl_->window_w) + "x" +
                                std::to_string(gl_->window_h) + " buffer");
  }
  const SceneInstance& inst = scene_->instance();
  if (view.camera >= static_cast<int>(inst.cameras.size())) {
    throw std::out_of_range("Renderer::renderColour: no camera " + std::to_string(view.camera));
  }
  const mjModel* m = scene_->model();
  gl_->makeCurrent();
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (view.camera >= 0) {
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = scene_->ids().camera[static_cast<std::size_t>(view.camera)];
  } else {
    cam.type = mjCAMERA_FREE;
    for (int i = 0; i < 3; ++i) cam.lookat[i] = view.lookat[i];
    cam.distance = view.distance;
    cam.azimuth = view.azimuth;
    cam.elevation = view.elevation;
  }
  mjv_updateScene(m, const_cast<mjData*>(world.data()), &gl_->option, nullptr, &cam, mjCAT_ALL, &gl_->scene);
  gl_->scene.flags[mjRND_SHADOW] = view.shadows ? 1 : 0;
  const mjrRect viewport{0, 0, width, height};
  mjr_render(viewport, &gl_->scene, &gl_->context_mjr);
  const size_t n = static_cast<size_t>(width) * height;
  gl_->rgb_raw.resize(3 * n);
  mjr_readPixels(gl_->rgb_raw.data(), nullptr, viewport, &gl_->context_mjr);
  rgb.resize(3 * n);
  for (int row = 0; row < height; ++row) {
    std::memcpy(&rgb[3 * static_cast<size_t>(row) * width], &gl_->rgb_raw[3 * static_cast<size_t>(height - 1 - row) * width],
                3 * static_cast<size_t>(width));
  }
}

void applyDepthNoise(const CameraNoise& noise, std::vector<float>& depth, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, noise.depth_sigma);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (float& z : depth) {
    if (z <= 0.0f) continue;
    if (noise.depth_sigma > 0) z = static_cast<float>(std::max(0.0, z + gauss(rng)));
    if (noise.dropout > 0 && unit(rng) < noise.dropout) z = 0.0f;
  }
}

}  // namespace graspsim::sim
