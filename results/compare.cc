#include "results/compare.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/json_reader.h"
#include "results/stats.h"
#include "results/summary.h"

namespace graspsim::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kBaselineFormat = "graspsim-baseline";
constexpr int kBaselineVersion = 1;
constexpr double kTimingWarning = 0.20;  // a median wall-time change beyond this is a warning

json readJson(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw CompareInputError(file.string() + ": error: cannot read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw CompareInputError(file.string() + ": error: not JSON: " + e.what());
  }
}

// A record as compare needs it; throws naming the field that is missing or of another type.
void addRecord(ResultSet& set, const json& r, const std::string& where, const std::string& path = "") {
  try {
    const common::JsonReader record(r, where, path);
    const std::string name = record.text("scenario");
    const uint64_t seed = record.count("seed");
    record.flag("success");
    record.text("outcome");
    record.number("wall_time_s", 0.0);
    record.text("dir", "");
    set.records[name][seed] = r;
  } catch (const common::JsonInputError& e) {
    throw CompareInputError(e.what());
  }
}

// A summary's scenarios (summary.json's, or a baseline's) into `set`; `folder` makes their
// files absolute (a baseline's are relative to it).
void addScenarios(ResultSet& set, const common::JsonReader& summary, const fs::path& folder) {
  try {
    for (const common::JsonReader& s : summary.objects("scenarios")) {
      const std::string name = s.text("scenario");
      set.sha256[name] = s.text("sha256", "");
      set.inputs_sha256[name] = s.text("inputs_sha256", "");
      const std::string file = s.text("file", "");
      set.file[name] = folder.empty() ? file : (folder / file).lexically_normal().string();
    }
  } catch (const common::JsonInputError& e) {
    throw CompareInputError(e.what());
  }
}

ResultSet loadBatchDir(const fs::path& dir) {
  ResultSet set;
  set.source = dir.string();
  const json summary = readJson(dir / "summary.json");
  addScenarios(set, common::JsonReader(summary, (dir / "summary.json").string()), {});
  const fs::path log = dir / "episodes.jsonl";
  std::ifstream in(log, std::ios::binary);
  if (!in) throw CompareInputError(log.string() + ": error: cannot read");
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (in.eof()) break;  // no newline: a record being written; not part of the results
    json r;
    try {
      r = json::parse(line);
    } catch (const json::exception&) {
      throw CompareInputError(log.string() + ":" + std::to_string(number) + ": error: not a JSON record");
    }
    addRecord(set, r, log.string() + ":" + std::to_string(number));
  }
  return set;
}

ResultSet loadBaseline(const fs::path& file) {
  const json b = readJson(file);
  const common::JsonReader baseline(b, file.string());
  ResultSet set;
  set.source = file.string();
  try {
    if (!b.is_object() || baseline.text("format", "") != kBaselineFormat)
      throw CompareInputError(file.string() + ": error: neither a batch directory nor a graspsim baseline file");
    const int64_t version = baseline.integer("version", 0);
    if (version > kBaselineVersion)
      throw CompareInputError(file.string() + ": error: baseline version " + std::to_string(version) +
                              " is newer than this graspsim reads (" + std::to_string(kBaselineVersion) + ")");
    addScenarios(set, baseline.object("summary"), fs::absolute(file).parent_path());
    for (const common::JsonReader& r : baseline.objects("episodes")) addRecord(set, r.value(), file.string(), r.path());
  } catch (const common::JsonInputError& e) {
    throw CompareInputError(e.what());
  }
  return set;
}

json rateOf(int successes, int n) {
  const auto [lo, hi] = wilsonInterval(successes, n);
  return {{"n", n}, {"successes", successes}, {"rate", n > 0 ? double(successes) / n : 0.0}, {"wilson95", {lo, hi}}};
}

double medianWall(const std::map<uint64_t, json>& records, const std::vector<uint64_t>& seeds) {
  std::vector<double> wall;
  for (uint64_t s : seeds) wall.push_back(records.at(s).value("wall_time_s", 0.0));
  return quantile(wall, 0.5);
}

std::string points(double fraction) { return formatted("%.1f points", 100 * fraction); }

// A warning when the scenario file, or else a file it reads, differs between the two sides.
json inputWarnings(const std::string& name, const ResultSet& base, const ResultSet& cand) {
  json warnings = json::array();
  const auto shaOf = [&name](const std::map<std::string, std::string>& hashes) {
    const auto it = hashes.find(name);
    return it != hashes.end() ? it->second : std::string();
  };
  const std::string base_sha = shaOf(base.sha256), cand_sha = shaOf(cand.sha256);
  const std::string base_inputs = shaOf(base.inputs_sha256), cand_inputs = shaOf(cand.inputs_sha256);
  if (!base_sha.empty() && !cand_sha.empty() && base_sha != cand_sha) {
    warnings.push_back("the scenario file differs from the baseline's (sha256 " + base_sha.substr(0, 12) + " then, " +
                       cand_sha.substr(0, 12) + " now): the same seed may be a different scene");
  } else if (!base_inputs.empty() && !cand_inputs.empty() && base_inputs != cand_inputs) {
    warnings.push_back("a file the episodes read (the robot model, an object's mesh or a --plugin file) differs "
                       "from the baseline's (inputs_sha256 " + base_inputs.substr(0, 12) + " then, " +
                       cand_inputs.substr(0, 12) + " now): the same seed may be a different scene");
  }
  return warnings;
}

json compareScenario(const std::string& name, const ResultSet& base, const ResultSet& cand,
                     const CompareOptions& options) {
  const auto& b = base.records.at(name);
  const auto& c = cand.records.at(name);
  std::vector<uint64_t> common, only_base, only_cand;
  for (const auto& [seed, r] : b) (c.count(seed) ? common : only_base).push_back(seed);
  for (const auto& [seed, r] : c)
    if (!b.count(seed)) only_cand.push_back(seed);
  json out = {{"scenario", name},
              {"seeds_compared", common.size()},
              {"seeds_only_in_baseline", only_base.size()},
              {"seeds_only_in_candidate", only_cand.size()}};
  json warnings = inputWarnings(name, base, cand), reasons = json::array();
  double base_rate = 0, cand_rate = 0, p = 1;
  if (!common.empty()) {
    int both = 0, neither = 0, regressed = 0, fixed = 0;
    json regressed_seeds = json::array();
    const std::string cand_file = [&] {
      const auto it = cand.file.find(name);
      return it != cand.file.end() && !it->second.empty() ? it->second : name + ".yaml";
    }();
    json changed_seeds = json::array();
    for (uint64_t seed : common) {
      const bool bs = b.at(seed).at("success").get<bool>(), cs = c.at(seed).at("success").get<bool>();
      both += bs && cs;
      neither += !bs && !cs;
      fixed += !bs && cs;
      regressed += bs && !cs;
      const json& r = c.at(seed);
      const bool changed = b.at(seed).at("outcome") != r.at("outcome");
      if (!(bs && !cs) && !(options.exact && changed)) continue;
      const json entry = {{"seed", seed},
                          {"baseline_outcome", b.at(seed).at("outcome")},
                          {"candidate_outcome", r.at("outcome")},
                          {"cause", r.value("failure", json())},
                          {"rerun", "graspsim run " + cand_file + " --seed " + std::to_string(seed) + " --explain"}};
      if (bs && !cs) regressed_seeds.push_back(entry);
      if (options.exact && changed) changed_seeds.push_back(entry);
    }
    if (options.exact) {
      out["changed_seeds"] = changed_seeds;
      if (!changed_seeds.empty())
        reasons.push_back(std::to_string(changed_seeds.size()) + " of " + std::to_string(common.size()) +
                          " seeds changed their outcome (--exact)");
    }
    p = mcnemarExact(regressed, fixed);
    const int n = static_cast<int>(common.size());
    base_rate = double(both + regressed) / n;
    cand_rate = double(both + fixed) / n;
    const auto [lo, hi] = newcombePaired(both, fixed, regressed, neither);  // candidate - baseline
    out["test"] = "paired: exact McNemar on the seeds both ran";
    out["paired"] = {{"both_succeed", both}, {"both_fail", neither}, {"regressed", regressed}, {"fixed", fixed}};
    out["baseline"] = rateOf(both + regressed, n);
    out["candidate"] = rateOf(both + fixed, n);
    out["difference"] = cand_rate - base_rate;
    out["newcombe95"] = {lo, hi};
    out["regressed_seeds"] = regressed_seeds;
    if (regressed > fixed && p < options.alpha)
      reasons.push_back("the rate is " + points(base_rate - cand_rate) + " lower, McNemar p = " +
                        formatted("%.3g", p) + " < alpha " + formatted("%g", options.alpha));
    const double base_wall = medianWall(b, common), cand_wall = medianWall(c, common);
    out["wall_time_p50_s"] = {{"baseline", base_wall}, {"candidate", cand_wall}};
    if (base_wall > 0 && std::abs(cand_wall / base_wall - 1) > kTimingWarning)
      warnings.push_back("median wall time per episode " + formatted("%.3f s", base_wall) + " -> " +
                         formatted("%.3f s", cand_wall) + " (" + formatted("%+.0f%%", 100 * (cand_wall / base_wall - 1)) + ")");
  } else {
    if (options.exact) out["changed_seeds"] = json::array();
    int bs = 0, cs = 0;
    for (const auto& [seed, r] : b) bs += r.at("success").get<bool>();
    for (const auto& [seed, r] : c) cs += r.at("success").get<bool>();
    const int bn = static_cast<int>(b.size()), cn = static_cast<int>(c.size());
    p = fisherExact(cs, cn - cs, bs, bn - bs);
    base_rate = double(bs) / bn;
    cand_rate = double(cs) / cn;
    const auto [lo, hi] = newcombeIndependent(cs, cn, bs, bn);
    out["test"] = "unpaired: Fisher's exact, the two sides share no seed";
    out["baseline"] = rateOf(bs, bn);
    out["candidate"] = rateOf(cs, cn);
    out["difference"] = cand_rate - base_rate;
    out["newcombe95"] = {lo, hi};
    out["regressed_seeds"] = json::array();
    if (cand_rate < base_rate && p < options.alpha)
      reasons.push_back("the rate is " + points(base_rate - cand_rate) + " lower, Fisher p = " + formatted("%.3g", p) +
                        " < alpha " + formatted("%g", options.alpha));
  }
  out["p_value"] = p;
  if (options.exact && !only_cand.empty())
    reasons.push_back(std::to_string(only_cand.size()) +
                      " seeds of the candidate are not in the baseline, which cannot "
                      "vouch for them (--exact): regenerate the baseline");
  if (options.max_drop && base_rate - cand_rate > *options.max_drop)
    reasons.push_back("the rate dropped " + formatted("%.1f points", 100 * (base_rate - cand_rate)) + ", more than --max-drop " +
                      formatted("%.1f points", 100 * *options.max_drop));
  out["regression"] = !reasons.empty();
  out["reasons"] = reasons;
  out["warnings"] = warnings;
  return out;
}

}  // namespace

ResultSet loadResults(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return loadBatchDir(path);
  if (!fs::exists(path, ec)) throw CompareInputError(path + ": error: no such file or directory");
  return loadBaseline(path);
}

json baselineOf(const json& summary, const std::vector<json>& records, const std::string& baseline_file) {
  const fs::path folder = fs::absolute(baseline_file).parent_path();
  json s = summary;
  for (json& sc : s["scenarios"]) {
    sc["file"] = fs::path(sc.value("file", "")).lexically_relative(folder).generic_string();
  }
  json episodes = json::array();
  for (const json& r : records) {
    json f = r.value("failure", json());
    if (f.is_object()) f.erase("stderr_tail");
    episodes.push_back({{"scenario", r.at("scenario")},
                        {"seed", r.at("seed")},
                        {"outcome", r.at("outcome")},
                        {"success", r.at("success")},
                        {"failure", f},
                        {"sim_time_s", r.value("sim_time_s", 0.0)},
                        {"wall_time_s", r.value("wall_time_s", 0.0)}});
  }
  return {{"format", kBaselineFormat}, {"version", kBaselineVersion}, {"summary", s}, {"episodes", episodes}};
}

std::string baselineText(const json& baseline) {
  std::string text = "{\n";
  for (const auto& [key, value] : baseline.items()) {
    if (key == "episodes") continue;
    text += json(key).dump() + ": " + value.dump(1) + ",\n";
  }
  text += "\"episodes\": [\n";
  const json& episodes = baseline.at("episodes");
  for (std::size_t i = 0; i < episodes.size(); ++i) text += episodes[i].dump() + (i + 1 < episodes.size() ? ",\n" : "\n");
  return text + "]}\n";
}

json compareResults(const ResultSet& baseline, const ResultSet& candidate, const CompareOptions& options) {
  json scenarios = json::array(), notes = json::array();
  bool regression = false;
  for (const auto& [name, records] : baseline.records) {
    if (!candidate.records.count(name)) {
      notes.push_back("scenario " + name + " is only in the baseline");
      continue;
    }
    json s = compareScenario(name, baseline, candidate, options);
    regression = regression || s["regression"].get<bool>();
    scenarios.push_back(std::move(s));
  }
  json unchecked = json::array();
  for (const auto& [name, records] : candidate.records) {
    if (baseline.records.count(name)) continue;
    if (options.exact) {
      unchecked.push_back(name);  // a failure of its own, below
    } else {
      notes.push_back("scenario " + name + " is only in the candidate");
    }
  }
  regression = regression || !unchecked.empty();
  if (scenarios.empty())
    throw CompareInputError(baseline.source + ", " + candidate.source + ": error: no scenario in common");
  json out = {{"baseline", baseline.source},
              {"candidate", candidate.source},
              {"alpha", options.alpha},
              {"exact", options.exact},
              {"verdict", regression ? "regression" : "pass"},
              {"scenarios", scenarios},
              {"notes", notes}};
  out["max_drop"] = options.max_drop ? json(*options.max_drop) : json();
  if (options.exact) out["unchecked_scenarios"] = unchecked;  // in the candidate only: --exact fails
  return out;
}

std::string compareText(const json& c) {
  std::ostringstream s;
  char line[512];
  std::snprintf(line, sizeof line, "%-22s %5s %-17s %-17s %-26s %9s  %s\n", "scenario", "seeds", "baseline",
                "candidate", "difference (95% Newcombe)", "p", "verdict");
  s << line;
  for (const json& sc : c.at("scenarios")) {
    const auto rate = [](const json& side) {
      return percent(side.at("rate").get<double>()) + " (" + std::to_string(side.at("successes").get<int>()) + "/" +
             std::to_string(side.at("n").get<int>()) + ")";
    };
    const json& nw = sc.at("newcombe95");
    const std::string diff = formatted("%+.1f", 100 * sc.at("difference").get<double>()) + " [" +
                             formatted("%+.1f", 100 * nw[0].get<double>()) + ", " + formatted("%+.1f", 100 * nw[1].get<double>()) +
                             "] pts";
    std::snprintf(line, sizeof line, "%-22s %5d %-17s %-17s %-26s %9.3g  %s\n", sc.at("scenario").get<std::string>().c_str(),
                  sc.at("seeds_compared").get<int>(), rate(sc.at("baseline")).c_str(), rate(sc.at("candidate")).c_str(),
                  diff.c_str(), sc.at("p_value").get<double>(), sc.at("regression").get<bool>() ? "REGRESSION" : "ok");
    s << line;
  }
  for (const json& sc : c.at("scenarios")) {
    const std::string name = sc.at("scenario").get<std::string>();
    s << name << ": " << sc.at("test").get<std::string>();
    if (sc.contains("paired")) {
      const json& p = sc.at("paired");
      s << "; both succeed " << p.at("both_succeed") << ", both fail " << p.at("both_fail") << ", regressed "
        << p.at("regressed") << ", fixed " << p.at("fixed");
    }
    if (sc.at("seeds_only_in_baseline").get<int>() > 0 || sc.at("seeds_only_in_candidate").get<int>() > 0)
      s << "; left out: " << sc.at("seeds_only_in_baseline") << " seeds only in the baseline, "
        << sc.at("seeds_only_in_candidate") << " only in the candidate";
    s << "\n";
    for (const json& r : sc.at("reasons")) s << "  regression: " << r.get<std::string>() << "\n";
    for (const json& w : sc.at("warnings")) s << "  warning: " << w.get<std::string>() << "\n";
    for (const json& r : sc.contains("changed_seeds") ? sc.at("changed_seeds") : sc.at("regressed_seeds")) {
      const json& f = r.at("cause");
      s << "  seed " << r.at("seed") << ": " << r.at("baseline_outcome").get<std::string>() << " -> "
        << r.at("candidate_outcome").get<std::string>();
      if (f.is_object()) s << " (" << f.value("layer", "") << ": " << f.value("reason", "") << " at " << f.value("stage", "") << ")";
      s << "\n    " << r.at("rerun").get<std::string>() << "\n";
    }
  }
  for (const json& n : c.at("notes")) s << "note: " << n.get<std::string>() << "\n";
  for (const json& n : c.value("unchecked_scenarios", json::array()))
    s << "regression: scenario " << n.get<std::string>()
      << " is not in the baseline, which cannot vouch for it (--exact)\n";
  s << "verdict: " << c.at("verdict").get<std::string>() << "\n";
  return s.str();
}

std::string compareJunit(const json& c) {
  std::ostringstream cases;
  int tests = 0, failures = 0;
  for (const json& sc : c.at("scenarios")) {
    ++tests;
    const std::string name = sc.at("scenario").get<std::string>();
    cases << "    <testcase classname=\"graspsim compare\" name=\"" << xmlEscaped(name) << "\"";
    if (!sc.at("regression").get<bool>()) {
      cases << "/>\n";
      continue;
    }
    ++failures;
    std::string message, text;
    for (const json& r : sc.at("reasons")) message += (message.empty() ? "" : "; ") + r.get<std::string>();
    for (const json& r : sc.contains("changed_seeds") ? sc.at("changed_seeds") : sc.at("regressed_seeds"))
      text += "seed " + std::to_string(r.at("seed").get<uint64_t>()) + ": " +
              r.at("baseline_outcome").get<std::string>() + " -> " + r.at("candidate_outcome").get<std::string>() +
              "\n  " + r.at("rerun").get<std::string>() + "\n";
    cases << ">\n      <failure type=\"regression\" message=\"" << xmlEscaped(message) << "\">" << xmlEscaped(text)
          << "</failure>\n    </testcase>\n";
  }
  for (const json& n : c.value("unchecked_scenarios", json::array())) {
    ++tests;
    ++failures;
    cases << "    <testcase classname=\"graspsim compare\" name=\"" << xmlEscaped(n.get<std::string>())
          << "\">\n      <failure type=\"regression\" message=\"not in the baseline, which cannot vouch for it "
             "(--exact)\"/>\n    </testcase>\n";
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"graspsim compare\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"0\">\n  <testsuite name=\"graspsim compare\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"0\" skipped=\"0\">\n"
      << cases.str() << "  </testsuite>\n</testsuites>\n";
  return xml.str();
}

}  // namespace graspsim::results
