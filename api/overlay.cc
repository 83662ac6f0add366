#include "api/overlay.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <stdexcept>

namespace graspsim::api {
namespace {

using perception::GraspCandidate;

const std::array<cv::Scalar, 6> kPalette = {cv::Scalar(0, 255, 255), cv::Scalar(255, 0, 255), cv::Scalar(255, 255, 0),
                                            cv::Scalar(0, 165, 255), cv::Scalar(0, 255, 0),   cv::Scalar(255, 128, 0)};

// Pixel of a world point seen by the frame's camera; nullopt behind the camera.
std::optional<cv::Point> project(const sim::RgbdFrame& f, const Eigen::Vector3f& p_W) {
  const Eigen::Vector3d p_C = f.X_WC.inverse() * p_W.cast<double>();
  if (p_C.z() <= 1e-6) return std::nullopt;
  const common::PinholeIntrinsics& k = f.intrinsics;
  return cv::Point(int(std::lround(k.fx * p_C.x() / p_C.z() + k.cx)),
                   int(std::lround(k.fy * p_C.y() / p_C.z() + k.cy)));
}

void drawSegment(cv::Mat& image, const sim::RgbdFrame& f, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                 const cv::Scalar& color, int thickness) {
  const std::optional<cv::Point> pa = project(f, a), pb = project(f, b);
  if (pa && pb) cv::line(image, *pa, *pb, color, thickness, cv::LINE_AA);
}

// The twelve edges of a box.
void drawBox(cv::Mat& image, const sim::RgbdFrame& f, const perception::Box& box, const cv::Scalar& color) {
  const auto corner = [&](int k) {
    const Eigen::Vector3f sign(k & 1 ? 0.5f : -0.5f, k & 2 ? 0.5f : -0.5f, k & 4 ? 0.5f : -0.5f);
    return Eigen::Vector3f(box.center + box.axes * sign.cwiseProduct(box.size));
  };
  for (int k = 0; k < 8; ++k) {
    for (int bit : {1, 2, 4}) {
      if (!(k & bit)) drawSegment(image, f, corner(k), corner(k | bit), color, 1);
    }
  }
}

// Inliers are cloud indices of the organized cloud, i.e. pixel indices; a cloud fused from
// several cameras starts with this frame's pixels, and its other points are not in the image.
void tintInliers(cv::Mat& image, const std::vector<int>& inliers, const cv::Scalar& color) {
  for (int i : inliers) {
    if (i >= image.rows * image.cols) continue;
    cv::Vec3b& px = image.at<cv::Vec3b>(i / image.cols, i % image.cols);
    for (int ch = 0; ch < 3; ++ch) px[ch] = cv::saturate_cast<uint8_t>(0.4 * px[ch] + 0.6 * color[ch]);
  }
}

// TCP dot, the finger opening across the closing direction and a 5 cm approach stub.
void drawGrasp(cv::Mat& image, const sim::RgbdFrame& f, const GraspCandidate& g, const cv::Scalar& color) {
  const Eigen::Vector3f half_opening = 0.5f * g.width * g.closing();
  drawSegment(image, f, g.position - half_opening, g.position + half_opening, color, 2);
  drawSegment(image, f, g.position - 0.05f * g.approach(), g.position, cv::Scalar(255, 255, 255), 1);
  if (const std::optional<cv::Point> p = project(f, g.position)) cv::circle(image, *p, 3, color, cv::FILLED);
}

}  // namespace

cv::Mat overlayImage(const sim::RgbdFrame& f, const perception::PerceptionResult* seen, int max_grasps) {
  cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data())), image;
  cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  if (seen == nullptr) return image;
  for (size_t d = 0; d < seen->detections.size(); ++d) {
    const perception::Detection& object = seen->detections[d];
    const cv::Scalar& color = kPalette[d % kPalette.size()];
    tintInliers(image, object.inliers(), color);
    if (object.shape == perception::Shape::kBox) {
      drawBox(image, f, object.box, color);
    } else {
      const Eigen::Vector3f half_axis = 0.5f * object.cylinder.height * object.cylinder.axis;
      drawSegment(image, f, object.cylinder.center - half_axis, object.cylinder.center + half_axis, color, 2);
    }
  }
  const std::vector<GraspCandidate>& grasps = seen->grasps.candidates;
  for (size_t g = 0; g < std::min(grasps.size(), size_t(std::max(0, max_grasps))); ++g) {
    drawGrasp(image, f, grasps[g], kPalette[size_t(grasps[g].object) % kPalette.size()]);
  }
  return image;
}

void writeImage(const cv::Mat& image, const std::string& path) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write " + path);
}

void writeThumbnail(const cv::Mat& image, const std::string& path, int width) {
  cv::Mat small;
  const int height = std::max(1, static_cast<int>(std::lround(double(image.rows) * width / image.cols)));
  cv::resize(image, small, cv::Size(width, height), 0, 0, cv::INTER_AREA);
  if (!cv::imwrite(path, small, {cv::IMWRITE_JPEG_QUALITY, 80})) throw std::runtime_error("cannot write " + path);
}

}  // namespace graspsim::api
