#include "runner/look.h"

#include <random>

#include "common/seeds.h"
#include "perception/filters.h"
#include "perception/normals.h"
#include "perception/public_types.h"
#include "sim/self_filter.h"

namespace graspsim::runner {

perception::PointCloud cloudOf(const sim::RgbdFrame& f) {
  return perception::cloudFromDepth(f.depth.data(), f.rgb.data(), f.intrinsics, f.X_WC);
}

TableView tableView(const scenario::TableSpec& table) {
  TableView v;
  v.height = table.height;
  v.center = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]);
  v.size = Eigen::Vector2d(table.size[0], table.size[1]);
  return v;
}

CameraView cameraView(const sim::RgbdFrame& frame, const std::string& name) {
  const common::PinholeIntrinsics& k = frame.intrinsics;
  return CameraView{name, k.width, k.height, k.fx, k.fy, k.cx, k.cy, frame.X_WC};
}

Look lookAt(const std::vector<sim::RgbdFrame>& frames, const scenario::Scenario& sc) {
  Look l;
  l.table = tableView(sc.table);
  // The working volume whose points get normals: the built-in detector's.
  const perception::PipelineOptions options = perception::worldFrameOptions(l.table, frames.front().X_WC);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const sim::RgbdFrame& frame = frames[f];
    l.cameras.push_back(cameraView(frame, sc.cameras[f].name));
    perception::PointCloud c = cloudOf(frame);
    l.robot_points_removed += sim::removeRobotPoints(frame, c.points);
    std::vector<Eigen::Vector3f> n = perception::estimateNormals(
        c, perception::cropBox(c, options.crop), frame.X_WC.translation().cast<float>(), options.normals);
    if (frames.size() == 1) {
      l.cloud = std::move(c);
      l.normals = std::move(n);
      break;
    }
    l.cloud.points.insert(l.cloud.points.end(), c.points.begin(), c.points.end());
    l.cloud.colors.insert(l.cloud.colors.end(), c.colors.begin(), c.colors.end());
    l.normals.insert(l.normals.end(), n.begin(), n.end());
  }
  if (frames.size() > 1) {
    l.cloud.width = static_cast<int>(l.cloud.points.size());
    l.cloud.height = 1;
    if (l.cloud.colors.size() != l.cloud.points.size()) l.cloud.colors.clear();
  }
  return l;
}

Look look(const std::vector<sim::RgbdFrame>& frames, const scenario::Scenario& sc, uint64_t seed, int look_index,
          EpisodeExtensions& extensions) {
  Look l = lookAt(frames, sc);
  const DetectionRequest request{
      l.cloud, l.normals, l.cameras, l.table,
      common::deriveSeed(seed, common::SeedStream::kPerception, static_cast<uint64_t>(look_index))};
  l.found = extensions.detect(request);
  l.seen = perception::fromPublic(l.found);
  return l;
}

std::vector<sim::RgbdFrame> lookFrames(sim::Renderer& renderer, const sim::World& world,
                                       const scenario::Scenario& scenario, sim::RgbdFrame first, uint64_t seed,
                                       int capture, bool noise) {
  std::vector<sim::RgbdFrame> frames;
  frames.push_back(std::move(first));
  if (!scenario.perception.fuse_cameras) return frames;
  const uint64_t capture_seed =
      common::deriveSeed(seed, common::SeedStream::kCameraNoise, static_cast<uint64_t>(capture));
  for (std::size_t c = 1; c < scenario.cameras.size(); ++c) {
    std::mt19937_64 rng(common::deriveSeed(capture_seed, common::SeedStream::kCameraNoise, c));
    frames.push_back(renderer.capture(world, static_cast<int>(c), noise ? &rng : nullptr));
  }
  return frames;
}

}  // namespace graspsim::runner
