// The sections of a scenario file, each parsed and validated over common's YAML layer into its
// part of a Scenario (private to scenario/: scenario.cc's parseRoot calls them in file order; parse_robot.cc,
// parse_objects.cc, parse_cameras.cc and parse_task.cc define them).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/yaml_diagnostics.h"
#include "scenario/cameras.h"
#include "scenario/objects.h"
#include "scenario/robot.h"
#include "scenario/task.h"

namespace graspsim::scenario {

using common::yaml::Parser;

void parseRobot(Parser& p, const YAML::Node& n, RobotSpec& robot);
void parseGripper(Parser& p, const YAML::Node& n, GripperSpec& gripper);
// Returns whether the table is error-free: objects are checked against it only then.
bool parseTable(Parser& p, const YAML::Node& n, TableSpec& table);
// A base below the table top, inside its footprint, is an error (every motion would collide).
void checkBaseAboveTable(Parser& p, const RobotSpec& robot, const TableSpec& table);
// `table`: null when the table section had errors (the objects are then not checked against it).
void parseObjects(Parser& p, const YAML::Node& n, const TableSpec* table, std::vector<ObjectSpec>& objects);
// The largest footprint radius over the support: a box's is its half-diagonal, a mesh's its
// farthest vertex from the z axis through its origin.
double maxFootprintRadius(const ObjectSpec& o);
void parseCameras(Parser& p, const YAML::Node& n, std::vector<CameraSpec>& cameras);
// `arm_dof`: the arm's joint count (a joint-space stage target gives one angle per joint).
void parseTask(Parser& p, const YAML::Node& n, const std::vector<ObjectSpec>& objects, const TableSpec* table,
               size_t arm_dof, TaskSpec& task);
void parseSuccess(Parser& p, const YAML::Node& n, SuccessSpec& success);
// success.min_lift that no episode of the task can reach: an error at min_lift (or, when it is
// the default, at task.lift or task.stages) naming the keys that disagree. `task` and `success`
// are the sections' nodes (null when absent); both sections parsed without errors.
void checkLiftReachable(Parser& p, const YAML::Node* task, const YAML::Node* success, const TaskSpec& spec,
                        const SuccessSpec& criteria);
void parseBudgets(Parser& p, const YAML::Node& n, BudgetSpec& budgets);

// Reports a second use of a name in the list `list` ("objects") at `n`; `seen` holds the
// names so far, one per entry.
void checkUniqueName(Parser& p, const YAML::Node& n, const std::string& list, size_t index,
                     const std::string& name, std::vector<std::string>& seen);

}  // namespace graspsim::scenario
