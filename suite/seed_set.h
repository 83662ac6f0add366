// Seed sets as users write them: "1-200", "1,5,9-12". Parsed into a sorted list of distinct
// seeds; overlaps and duplicates are merged and said so, malformed parts are errors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace graspsim::suite {

struct SeedSet {
  std::vector<uint64_t> seeds;     // sorted, distinct
  std::vector<std::string> notes;  // "seed 5 is given twice", "9-12 overlaps 10-20"
};

// Throws std::invalid_argument naming the bad part: "5-2" (a range must not run backwards),
// "abc", "", "1,,2", a range of more than 1,000,000 seeds.
SeedSet parseSeedSet(const std::string& text);

// The shortest text parseSeedSet reads back as `seeds` (sorted, distinct): {1,2,3,7} -> "1-3,7".
std::string formatSeedSet(const std::vector<uint64_t>& seeds);

}  // namespace graspsim::suite
