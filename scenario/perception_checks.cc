#include "scenario/perception_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "common/pinhole_intrinsics.h"
#include "scenario/colour.h"
#include "scenario/sample.h"

namespace graspsim::scenario {

// The 15 mm is perception::PipelineOptions::min_height_above_plane; the colour test is
// runner::matchTarget's.
std::vector<std::string> targetPerceptionErrors(const Scenario& s) {
  std::vector<std::string> errors;
  const auto error = [&](const SourceLoc& at, const std::string& message) {
    errors.push_back(at.str() + ": error: " + message);
  };
  constexpr double kMinVisibleHeight = 0.025;
  const ObjectSpec* target = nullptr;
  for (const ObjectSpec& o : s.objects) {
    if (o.name == s.task.target && !o.count) target = &o;
  }
  if (target == nullptr) return errors;
  const std::string what = "the target '" + target->name + "'";
  if (target->height.lo() < kMinVisibleHeight) {
    error(target->loc, what + " may be " + std::to_string(int(std::lround(target->height.lo() * 1000))) +
                             " mm tall: perception removes everything within 15 mm of the table top and sees "
                             "an object from 25 mm up");
  }
  const auto rgb = [](const std::array<float, 4>& c) { return Eigen::Vector3d(c[0], c[1], c[2]); };
  for (const ObjectSpec& o : s.objects) {
    if (&o == target) continue;
    const double d = colourDistance(rgb(o.rgba), rgb(target->rgba));
    if (d <= kMaxSameColourDistance) {
      std::ostringstream m;
      m << what << " has nearly the colour of object '" << o.name << "' (colour distance " << std::setprecision(2) << d
        << ", at most " << kMaxSameColourDistance
        << " is the same colour): perception tells the target from the other objects by its colour; give one of "
           "them another 'color'";
      error(target->loc, m.str());
    }
  }
  if (s.cameras.empty()) return errors;
  const CameraSpec& cam = s.cameras.front();
  Eigen::Vector3d eye = Eigen::Vector3d::Zero(), aim = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    eye[i] = 0.5 * (cam.position[i].lo() + cam.position[i].hi());
    if (cam.look_at) aim[i] = 0.5 * ((*cam.look_at)[i].lo() + (*cam.look_at)[i].hi());
  }
  const Eigen::Matrix3d R = cam.look_at ? lookAtRotation(eye, aim) : cam.quaternion->toRotationMatrix();
  const common::PinholeIntrinsics K = common::PinholeIntrinsics::fromFovy(cam.width, cam.height, cam.fovy_deg);
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d w(corner & 1 ? target->xy[0].hi() : target->xy[0].lo(),
                            corner & 2 ? target->xy[1].hi() : target->xy[1].lo(),
                            s.table.height + (corner & 4 ? target->height.hi() : 0.0));
    const Eigen::Vector3d c = R.transpose() * (w - eye);
    const double u = K.fx * c.x() / c.z() + K.cx, v = K.fy * c.y() / c.z() + K.cy;
    if (c.z() > cam.near && u >= -0.5 && u <= cam.width - 0.5 && v >= -0.5 && v <= cam.height - 0.5) continue;
    std::ostringstream m;
    m << what << " may stand outside the view of camera '" << cam.name << "' (the first, which episodes look through): "
      << "its position range reaches (" << w.x() << ", " << w.y() << ", " << w.z() << ")";
    if (c.z() > cam.near) {
      m << ", which projects to pixel (" << std::lround(u) << ", " << std::lround(v) << ") of " << cam.width << " x "
        << cam.height;
    } else {
      m << ", behind the camera";
    }
    error(cam.loc, m.str());
    break;
  }
  return errors;
}

}  // namespace graspsim::scenario
