#include "runner/look.h"

#include <random>

#include "common/seeds.h"
#include "perception/filters.h"
#include "perception/normals.h"
#include "sim/self_filter.h"

namespace graspsim::runner {

perception::PointCloud cloudOf(const sim::RgbdFrame& f) {
  return perception::cloudFromDepth(f.depth.data(), f.rgb.data(), f.intrinsics, f.X_WC);
}

perception::PipelineOptions worldFrameOptions(const scenario::TableSpec& table, const Eigen::Isometry3d& X_WC) {
  perception::PipelineOptions options;
  options.viewpoint = X_WC.translation().cast<float>();
  const Eigen::Vector2d half_size(0.5 * table.size[0], 0.5 * table.size[1]);
  const Eigen::Vector2d lo = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) - half_size;
  const Eigen::Vector2d hi = Eigen::Vector2d(table.center_xy[0], table.center_xy[1]) + half_size;
  options.crop = Eigen::AlignedBox3f(Eigen::Vector3f(float(lo.x()), float(lo.y()), float(table.height - 0.05)),
                                     Eigen::Vector3f(float(hi.x()), float(hi.y()), float(table.height + 0.5)));
  return options;
}

Look look(const sim::RgbdFrame& frame, const scenario::TableSpec& table, uint64_t seed,
          int look_index) {
  Look l;
  l.cloud = cloudOf(frame);
  l.robot_points_removed = sim::removeRobotPoints(frame, l.cloud.points);
  l.options = worldFrameOptions(table, frame.X_WC);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, static_cast<uint64_t>(look_index)));
  l.seen = perception::runPipeline(l.cloud, l.options, rng);
  return l;
}

Look look(const std::vector<sim::RgbdFrame>& frames, const scenario::TableSpec& table, uint64_t seed, int look_index) {
  if (frames.size() == 1) return look(frames.front(), table, seed, look_index);
  Look l;
  l.cameras = static_cast<int>(frames.size());
  l.options = worldFrameOptions(table, frames.front().X_WC);
  std::vector<Eigen::Vector3f> normals;
  for (const sim::RgbdFrame& frame : frames) {
    perception::PointCloud c = cloudOf(frame);
    l.robot_points_removed += sim::removeRobotPoints(frame, c.points);
    const std::vector<Eigen::Vector3f> n = perception::estimateNormals(
        c, perception::cropBox(c, l.options.crop), frame.X_WC.translation().cast<float>(), l.options.normals);
    l.cloud.points.insert(l.cloud.points.end(), c.points.begin(), c.points.end());
    l.cloud.colors.insert(l.cloud.colors.end(), c.colors.begin(), c.colors.end());
    normals.insert(normals.end(), n.begin(), n.end());
  }
  l.cloud.width = static_cast<int>(l.cloud.points.size());
  l.cloud.height = 1;
  if (l.cloud.colors.size() != l.cloud.points.size()) l.cloud.colors.clear();
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPerception, static_cast<uint64_t>(look_index)));
  l.seen = perception::runPipeline(l.cloud, normals, l.options, rng);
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
