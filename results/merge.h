// `graspsim merge`: shards of a suite (batch directories) as one batch.
#pragma once

#include <string>
#include <vector>

#include "results/outputs.h"

namespace graspsim::results {

// `graspsim merge DIR... --out OUT`: the shards (or any disjoint batches) of one suite as one
// batch: OUT/episodes.jsonl in scenario and seed order (each record's directory relative to
// OUT), its summary, report, JUnit and baseline. Returns 2, naming the problem, for a DIR that
// cannot be read, a scenario whose file differs between DIRs, an episode in two DIRs, or
// episodes of the suite that no DIR holds (unless allow_missing); 0 when merged.
int runMerge(const std::vector<std::string>& dirs, const std::string& out, bool allow_missing,
             const OutputFiles& files, bool quiet);

}  // namespace graspsim::results
