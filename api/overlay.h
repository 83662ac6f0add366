// The overlay image of a capture: the rendered colour image with each detected cylinder's
// inliers tinted, its axis drawn, and the best grasps (TCP, closing direction and approach).
// `graspsim perceive` writes it as overlay.png, an episode of `graspsim run` or a batch beside
// its images, and the batch report shows its thumbnail.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "perception/pipeline.h"
#include "sim/camera.h"

namespace graspsim::api {

// BGR image; `seen` may be null (an image without findings, e.g. the ground-truth world).
cv::Mat overlayImage(const sim::RgbdFrame& frame, const perception::PerceptionResult* seen, int max_grasps = 5);

// Write `image` as PNG/JPEG by the extension, or as a JPEG thumbnail `width` pixels wide; throw
// std::runtime_error naming the file that cannot be written.
void writeImage(const cv::Mat& image, const std::string& path);
void writeThumbnail(const cv::Mat& image, const std::string& path, int width = 320);

}  // namespace graspsim::api
