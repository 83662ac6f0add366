// The robot model as the scene includes it. A user's MJCF comes from another project and often
// from a newer MuJoCo: this reads it with line numbers (tinyxml2) and makes it one self-contained
// document MuJoCo 2.2 can include from memory (a URDF is converted first, robot_files/urdf_to_mjcf):
//   - <include> files are inlined (their paths relative to the model file's folder, as in
//     MuJoCo);
//   - every asset's file becomes an absolute path, resolved as MuJoCo 2.2 does against the
//     model file's folder and the compiler's meshdir (mesh, skin) or texturedir (texture; an
//     hfield takes the folder only). A scene compiled from memory has no folder, so relative
//     paths would otherwise follow the working directory;
//   - <keyframe> is dropped with a note: the scene adds objects with free joints, which change
//     qpos's size, and the scenario's robot.home is the start pose;
//   - a frame given as a body and an offset (robot.names.tcp / flange) becomes a site there;
//   - keywords newer than MuJoCo 2.2 are errors at their file:line, with the 2.2 replacement
//     (MuJoCo's own message for them says "line 0" once the file is included).
#pragma once

#include <set>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "robot_files/robot_file_error.h"
#include "scenario/scenario.h"

namespace graspsim::robot_files {

struct RobotFile {
  std::string xml;                 // a <mujoco> document: the model, prepared as above
  std::vector<std::string> notes;  // "file:line: note: ..." for each change made
  std::string tcp_site, flange_site;  // the sites to look up (the named ones, or graspsim's)
  std::set<std::string> geom_names;   // every name="" of a <geom>: the scene's contact pairs
                                      // may only name these, or MuJoCo refuses the whole scene
  // Every file the model is made from, in the order read: the model, its includes, its assets
  // (meshes, textures, ...; of a URDF, the meshes it names). A batch's provenance hashes them.
  std::vector<std::string> files;
};

// Throws RobotFileError with every problem found, one a line, each "file:line: error: ...".
RobotFile prepareRobotFile(const scenario::RobotSpec& robot);

// The name under which a scene's MJCF includes the prepared robot (both live in a MuJoCo VFS).
inline constexpr const char* kRobotFileName = "graspsim_robot.xml";

// Compiles from memory the robot alone, or a scene that includes it as kRobotFileName; nullptr
// with MuJoCo's message in error on failure.
mjModel* compileRobotAlone(const RobotFile& robot, std::string& error);
mjModel* compileScene(const RobotFile& robot, const std::string& scene_xml, std::string& error);

}  // namespace graspsim::robot_files
