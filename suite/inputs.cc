#include "suite/inputs.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>

#include "common/sha256.h"
#include "common/yaml_diagnostics.h"
#include "robot_files/robot_file.h"
#include "scenario/perception_checks.h"
#include "suite/seed_set.h"

namespace graspsim::suite {
namespace {

namespace fs = std::filesystem;

std::string where(const std::string& file, const YAML::Mark& m) {
  return file + ":" + std::to_string(std::max(1, m.line + 1)) + ":" + std::to_string(std::max(1, m.column + 1));
}

std::string join(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : "\n") + l;
  return out;
}

struct Collector {
  bool perceives = true;  // the episodes perceive: their targets must be perceivable
  const ExtraChecks* extra = nullptr;
  std::vector<std::string> errors, notes;
  std::map<std::string, BatchEntry> by_file;  // absolute path -> entry

  // Validates the scenario and adds its seeds; `at` names the place that gave them.
  void add(const std::string& path, const SeedSet& seeds, const std::string& at) {
    std::error_code ec;
    const std::string file = fs::weakly_canonical(fs::absolute(path), ec).string();
    if (!fs::is_regular_file(file)) {
      errors.push_back(at + ": error: scenario file '" + path + "' does not exist");
      return;
    }
    auto it = by_file.find(file);
    if (it == by_file.end()) {
      try {
        const scenario::Scenario scenario = scenario::loadScenario(file);
        if (perceives) {
          const std::vector<std::string> hazards = scenario::targetPerceptionErrors(scenario);
          if (!hazards.empty()) {
            errors.insert(errors.end(), hazards.begin(), hazards.end());
            return;
          }
        }
        if (extra->errors) {
          const std::vector<std::string> more = extra->errors(scenario);
          if (!more.empty()) {
            errors.insert(errors.end(), more.begin(), more.end());
            return;
          }
        }
        notes.insert(notes.end(), scenario.warnings.begin(), scenario.warnings.end());
        if (extra->warnings) {
          const std::vector<std::string> more = extra->warnings(scenario);
          notes.insert(notes.end(), more.begin(), more.end());
        }
        BatchEntry e;
        e.name = scenario.name;
        e.file = file;
        e.sha256 = common::sha256OfFile(file);
        e.inputs_sha256 = inputsSha256(file, scenario, extra->plugin_sha256s);
        it = by_file.emplace(file, std::move(e)).first;
      } catch (const scenario::ScenarioError& err) {
        errors.insert(errors.end(), err.errors().begin(), err.errors().end());
        return;
      } catch (const std::runtime_error& err) {  // the robot model (robot_files::RobotFileError) or a file it names
        std::istringstream lines(err.what());
        for (std::string line; std::getline(lines, line);) errors.push_back(line);
        return;
      }
    } else {
      notes.push_back(at + ": note: " + path + " is named again; its seeds are merged");
    }
    for (const std::string& n : seeds.notes) notes.push_back(at + ": note: " + n);
    std::vector<uint64_t>& all = it->second.seeds;
    all.insert(all.end(), seeds.seeds.begin(), seeds.seeds.end());
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
  }

  // `only`: --seeds, which keeps of each entry the seeds it also lists.
  void addSuite(const std::string& suite, const YAML::Node& root, const std::optional<SeedSet>& only) {
    const fs::path dir = fs::absolute(suite).parent_path();
    if (root.size() == 0) errors.push_back(where(suite, root.Mark()) + ": error: the suite lists no scenarios");
    std::size_t i = 0;
    for (const YAML::Node& entry : root) {
      std::string key(1, '[');  // appended: GCC 12 warns falsely (-Wrestrict) on "[" + ...
      key.append(std::to_string(i++)).push_back(']');
      if (!entry.IsMap() || !entry["scenario"] || !entry["seeds"]) {
        errors.push_back(where(suite, entry.Mark()) + ": error: suite entry " + key +
                         " must be a map {scenario: FILE, seeds: RANGES}");
        continue;
      }
      for (const auto& kv : entry) {
        const std::string k = kv.first.as<std::string>("");
        if (k != "scenario" && k != "seeds") {
          errors.push_back(where(suite, kv.first.Mark()) + ": error: unknown key '" + k + "' in suite entry " + key +
                           "; expected one of: scenario, seeds");
        }
      }
      const YAML::Node s = entry["seeds"];
      SeedSet seeds;
      try {
        seeds = parseSeedSet(s.IsScalar() ? s.Scalar() : "");
      } catch (const std::invalid_argument& e) {
        errors.push_back(where(suite, s.Mark()) + ": error: 'seeds' of suite entry " + key + ": " + e.what());
        continue;
      }
      const std::string path = entry["scenario"].as<std::string>("");
      if (only) {
        std::vector<uint64_t> kept;
        std::set_intersection(seeds.seeds.begin(), seeds.seeds.end(), only->seeds.begin(), only->seeds.end(),
                              std::back_inserter(kept));
        if (kept.empty()) {
          notes.push_back(where(suite, s.Mark()) + ": note: --seeds leaves suite entry " + key + " no seed; skipped");
          continue;
        }
        seeds.seeds = std::move(kept);
      }
      add((dir / path).string(), seeds, where(suite, entry["scenario"].Mark()));
    }
  }
};

}  // namespace

std::string inputsSha256(const std::string& scenario_file, const scenario::Scenario& scenario,
                         const std::vector<std::string>& also) {
  std::string hashes = common::sha256OfFile(scenario_file) + "\n";
  for (const std::string& f : robot_files::prepareRobotFile(scenario.robot).files)
    hashes += common::sha256OfFile(f) + "\n";
  for (const scenario::ObjectSpec& o : scenario.objects) {
    for (const std::string& f : o.mesh_files) hashes += common::sha256OfFile(f) + "\n";
  }
  if (scenario.perception.grasp_process) {
    for (const std::string& f : scenario.perception.grasp_process->files) hashes += common::sha256OfFile(f) + "\n";
  }
  for (const std::string& h : also) hashes += h + "\n";
  return common::sha256Of(hashes);
}

BatchInputError::BatchInputError(std::vector<std::string> errors)
    : std::runtime_error(join(errors)), errors_(std::move(errors)) {}

BatchInputs loadBatchInputs(const std::vector<std::string>& arguments, const std::optional<std::string>& seeds,
                            bool perceives, const ExtraChecks& extra) {
  Collector c;
  c.perceives = perceives;
  c.extra = &extra;
  std::optional<SeedSet> scenario_seeds;
  if (seeds) {
    try {
      scenario_seeds = parseSeedSet(*seeds);
    } catch (const std::invalid_argument& e) {
      c.errors.push_back(std::string("--seeds: error: ") + e.what());
    }
  }
  if (arguments.empty()) c.errors.push_back("graspsim batch: error: no scenario or suite given");
  for (const std::string& arg : arguments) {
    if (!fs::is_regular_file(arg)) {
      c.errors.push_back(arg + ": error: no such file");
      continue;
    }
    if (fs::file_size(arg) > (16u << 20)) {
      c.errors.push_back(arg + ": error: more than 16 MB; a scenario or a suite is a few kB of YAML");
      continue;
    }
    std::ifstream in(arg, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    YAML::Node root;
    try {
      root = common::yaml::loadOneDocument(text);
    } catch (const YAML::Exception& e) {
      c.errors.push_back(where(arg, e.mark) + ": error: " + e.msg);
      continue;
    }
    if (root.IsSequence()) {
      if (!seeds || scenario_seeds) c.addSuite(arg, root, scenario_seeds);
    } else if (!seeds) {
      c.errors.push_back(arg + ": error: a scenario argument needs --seeds (like --seeds 1-100)");
    } else if (scenario_seeds) {
      c.add(arg, *scenario_seeds, arg);
    }
  }
  // Two files of one scenario name would share DIR/<name>/.
  std::map<std::string, std::string> names;
  BatchInputs out;
  for (auto& [file, entry] : c.by_file) {
    const auto [it, fresh] = names.emplace(entry.name, file);
    if (!fresh)
      c.errors.push_back(file + ": error: scenario name '" + entry.name + "' is also the name of " + it->second);
    out.entries.push_back(entry);
  }
  if (!c.errors.empty()) throw BatchInputError(c.errors);
  std::sort(out.entries.begin(), out.entries.end(),
            [](const BatchEntry& a, const BatchEntry& b) { return a.name < b.name; });
  out.notes = std::move(c.notes);
  return out;
}

Shard parseShard(const std::string& text) {
  const std::size_t slash = text.find('/');
  const auto number = [&](const std::string& part) {
    int v = -1;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || v < 0)
      throw std::invalid_argument("'" + text + "' is not a shard; write INDEX/COUNT, like 0/4");
    return v;
  };
  if (slash == std::string::npos) throw std::invalid_argument("'" + text + "' is not a shard; write INDEX/COUNT, like 0/4");
  const Shard shard{number(text.substr(0, slash)), number(text.substr(slash + 1))};
  if (shard.count < 1) throw std::invalid_argument("'" + text + "': the shard count must be at least 1");
  if (shard.index >= shard.count)
    throw std::invalid_argument("'" + text + "': the shard index must be below the count (they count from 0)");
  return shard;
}

BatchInputs selectShard(const BatchInputs& inputs, const Shard& shard) {
  BatchInputs out;
  out.notes = inputs.notes;
  std::size_t position = 0;
  for (const BatchEntry& e : inputs.entries) {  // sorted by name, seeds sorted
    BatchEntry mine = e;
    mine.seeds.clear();
    mine.suite_seeds = e.suite_seeds.empty() ? e.seeds : e.suite_seeds;
    for (uint64_t seed : e.seeds) {
      if (position++ % static_cast<std::size_t>(shard.count) == static_cast<std::size_t>(shard.index))
        mine.seeds.push_back(seed);
    }
    if (!mine.seeds.empty()) out.entries.push_back(std::move(mine));
  }
  return out;
}

}  // namespace graspsim::suite
