// Parsing of a custom stage tree against the stage catalogue (private to scenario/: the
// scenario parser's task section calls it).
#pragma once

#include <string>
#include <vector>

#include "common/yaml_diagnostics.h"
#include "scenario/task.h"

namespace graspsim::scenario {

// Parses the non-empty list of stages at `path` ("task.stages") into `out`, reporting every
// error to `p`. `has_place`: whether task.place is given (generate_place_pose needs it);
// `arm_dof`: the arm's joint count (a joint-space target gives one angle per joint).
void parseStageTree(common::yaml::Parser& p, const YAML::Node& n, const std::string& path, bool has_place,
                    size_t arm_dof, std::vector<StageSpec>& out);

}  // namespace graspsim::scenario
