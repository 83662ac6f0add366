// A grasp generator that is a process, in any language (docs/protocol.md): graspsim starts it
// once per graspsim process (once per batch worker) and, per request, writes one JSON line (the
// target and the other detections, the cameras, the table, the scene, the gripper, the robot's
// base, and the cloud as a PLY file's path) and reads one JSON line of candidates back, within
// the timeout. A process that cannot start, dies, answers what is not valid or misses its timeout
// is an error naming it (the episode's plugin_error); a killed or dead one is started again for the
// next request.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <graspsim/perception.h>

namespace graspsim::extensions {

inline constexpr int kGraspProtocolVersion = 1;

// "python3 grasp_server.py": the command with each path shortened to its file name.
std::string processName(const std::vector<std::string>& command);

// A generator over the shared process of `command`; throws std::runtime_error from generate()
// naming what went wrong.
std::unique_ptr<GraspGenerator> makeProcessGraspGenerator(const std::vector<std::string>& command, double timeout_s);

}  // namespace graspsim::extensions
