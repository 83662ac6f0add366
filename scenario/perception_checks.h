// Whether perception can see a scenario's target at all: checked before any episode perceives.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace graspsim::scenario {

// Why perception could not find the scenario's target in some episode, as "file:line:column:
// error: ..." lines (empty when it can): a target perception cannot see would end every episode
// as a miss, which says nothing about the grasp. Checked before any episode that perceives
// (`run`, `batch` and `perceive` without --oracle); the oracle is told the truth and needs none
// of it:
//  - the target stands at least 25 mm tall (perception drops the 15 mm above the table top);
//  - no other object has its colour (scenario/colour.h): the target is told apart by its colour;
//  - the first camera (the one episodes look through) sees every corner of the box the target's
//    centre may be drawn in, from the table top to its highest top.
std::vector<std::string> targetPerceptionErrors(const Scenario& s);

}  // namespace graspsim::scenario
