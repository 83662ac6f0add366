#include "suite/seed_set.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace graspsim::suite {
namespace {

constexpr uint64_t kMaxSeeds = 1000000;  // a typo like 1-1e9 must not allocate gigabytes

uint64_t parseSeed(const std::string& text, const std::string& part) {
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw std::invalid_argument("'" + part + "' is not a seed or a range of seeds (like 7 or 1-200)");
  }
  return v;
}

}  // namespace

SeedSet parseSeedSet(const std::string& text) {
  if (text.empty()) throw std::invalid_argument("the seed list is empty");
  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string part = text.substr(start, comma - start);
    const std::size_t dash = part.find('-');
    const uint64_t lo = parseSeed(part.substr(0, dash), part);
    const uint64_t hi = dash == std::string::npos ? lo : parseSeed(part.substr(dash + 1), part);
    if (hi < lo)
      throw std::invalid_argument("'" + part + "' runs backwards (write " + std::to_string(hi) + "-" +
                                  std::to_string(lo) + ")");
    if (hi - lo >= kMaxSeeds) throw std::invalid_argument("'" + part + "' has more than 1000000 seeds");
    ranges.emplace_back(lo, hi);
    start = comma + 1;
  }
  SeedSet set;
  for (std::size_t i = 0; i < ranges.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (ranges[i].first <= ranges[j].second && ranges[j].first <= ranges[i].second) {
        set.notes.push_back("seeds " + std::to_string(std::max(ranges[i].first, ranges[j].first)) + "-" +
                            std::to_string(std::min(ranges[i].second, ranges[j].second)) +
                            " are given twice; each runs once");
      }
    }
    for (uint64_t s = ranges[i].first;; ++s) {
      set.seeds.push_back(s);
      if (s == ranges[i].second) break;
    }
    if (set.seeds.size() > kMaxSeeds) throw std::invalid_argument("more than 1000000 seeds");
  }
  std::sort(set.seeds.begin(), set.seeds.end());
  set.seeds.erase(std::unique(set.seeds.begin(), set.seeds.end()), set.seeds.end());
  return set;
}

std::string formatSeedSet(const std::vector<uint64_t>& seeds) {
  std::string text;
  for (std::size_t i = 0; i < seeds.size();) {
    std::size_t j = i;
    while (j + 1 < seeds.size() && seeds[j + 1] == seeds[j] + 1) ++j;
    if (!text.empty()) text += ',';
    text += std::to_string(seeds[i]);
    if (j > i) {
      text += '-';
      text += std::to_string(seeds[j]);
    }
    i = j + 1;
  }
  return text;
}

}  // namespace graspsim::suite
