// A grasp request about nothing (an empty detection, cloud and scene; one camera at the
// origin): for a generator whose answer does not depend on it, a stand-in that isolates the
// call.
#pragma once

#include <graspsim/perception.h>

#include <vector>

namespace graspsim::testing {

struct EmptyGraspRequest {
  Detection target;
  Detections detections;
  PointCloud cloud;
  std::vector<CameraView> cameras{CameraView{}};
  TableView table;
  std::vector<SceneObject> scene;
  GripperView gripper;
  GraspRequest get() const {
    return {target, 0, detections, cloud, cameras, table, scene, gripper, Eigen::Isometry3d::Identity(), 0};
  }
};

}  // namespace graspsim::testing
