#include "results/summary.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <sstream>
#include <vector>

#include "graspsim_git_commit.h"  // generated at build time: GRASPSIM_GIT_COMMIT
#include "results/stats.h"
#include "suite/seed_set.h"

#ifndef GRASPSIM_VERSION
#define GRASPSIM_VERSION "unknown"
#endif

namespace graspsim::results {

using suite::BatchEntry;
using suite::BatchInputs;
using suite::formatSeedSet;

namespace {

using nlohmann::json;

// The median of each key of the records' `field` objects, over the records that have it.
json mediansOf(const std::vector<const json*>& records, const char* field) {
  std::map<std::string, std::vector<double>> values;
  for (const json* r : records) {
    const auto it = r->find(field);
    if (it == r->end() || !it->is_object()) continue;
    for (const auto& [name, v] : it->items()) {
      if (v.is_number()) values[name].push_back(v.get<double>());
    }
  }
  json medians = json::object();
  for (auto& [name, v] : values) medians[name] = quantile(std::move(v), 0.5);
  return medians;
}

// The median compute time of each task stage over the records' "stage_ms" lists ({stage, ms}),
// the stages in the order they first appear (the task tree's order).
json stageMediansOf(const std::vector<const json*>& records) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> values;
  for (const json* r : records) {
    const auto it = r->find("stage_ms");
    if (it == r->end() || !it->is_array()) continue;
    for (const json& s : *it) {
      const std::string stage = s.at("stage").get<std::string>();
      if (values.find(stage) == values.end()) order.push_back(stage);
      values[stage].push_back(s.at("ms").get<double>());
    }
  }
  json medians = json::array();
  for (const std::string& stage : order) medians.push_back({{"stage", stage}, {"ms", quantile(values[stage], 0.5)}});
  return medians;
}

json statsOf(const std::vector<const json*>& records) {
  int n = 0, successes = 0;
  std::map<std::string, int> outcomes, layers;
  std::vector<double> wall, sim;
  for (const json* r : records) {
    ++n;
    successes += r->at("success").get<bool>() ? 1 : 0;
    ++outcomes[r->at("outcome").get<std::string>()];
    if (r->contains("failure") && r->at("failure").is_object()) ++layers[r->at("failure").value("layer", "unknown")];
    wall.push_back(r->at("wall_time_s").get<double>());
    sim.push_back(r->at("sim_time_s").get<double>());
  }
  const auto [lo, hi] = wilsonInterval(successes, n);
  return {{"n", n},
          {"successes", successes},
          {"rate", n > 0 ? static_cast<double>(successes) / n : 0.0},
          {"wilson95", {lo, hi}},
          {"outcomes", outcomes},
          {"failure_layers", layers},
          {"wall_time_s", {{"p50", quantile(wall, 0.5)}, {"p95", quantile(wall, 0.95)}}},
          {"sim_time_s", {{"p50", quantile(sim, 0.5)}, {"p95", quantile(sim, 0.95)}}},
          {"compute_ms_p50", mediansOf(records, "timings_ms")},
          {"stage_compute_ms_p50", stageMediansOf(records)}};
}

std::string utcNow() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// "2.2.2" from mj_version()'s 222.
std::string mujocoVersion() {
  const int v = mj_version();
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

}  // namespace

json summarise(const BatchInputs& inputs, const Records& records, const RunInfo& run) {
  json scenarios = json::array(), hashes = json::object(), seeds = json::object();
  std::vector<const json*> all;
  for (const BatchEntry& e : inputs.entries) {
    std::vector<const json*> mine;
    for (uint64_t seed : e.seeds) {
      const auto it = records.find({e.name, seed});
      if (it != records.end()) mine.push_back(&it->second);
    }
    json s = statsOf(mine);
    s["scenario"] = e.name;
    s["file"] = e.file;
    s["sha256"] = e.sha256;
    s["inputs_sha256"] = e.inputs_sha256;
    s["seeds"] = formatSeedSet(e.seeds);
    s["suite_seeds"] = formatSeedSet(e.suite_seeds.empty() ? e.seeds : e.suite_seeds);  // what merge expects
    s["missing"] = e.seeds.size() - mine.size();  // not run (yet): an interrupted batch
    scenarios.push_back(s);
    hashes[e.name] = e.sha256;
    seeds[e.name] = s["seeds"];
    all.insert(all.end(), mine.begin(), mine.end());
  }
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  json total = statsOf(all);
  total["episodes_per_minute"] = run.wall_s > 0 ? 60.0 * run.ran / run.wall_s : 0.0;
  json provenance = {{"graspsim_version", GRASPSIM_VERSION},
                     {"git_commit", GRASPSIM_GIT_COMMIT},
                     {"mujoco_version", mujocoVersion()},
                     {"scenario_sha256", hashes},
                     {"seeds", seeds},
                     {"world_model", run.oracle ? "ground_truth" : "perception"},
                     {"workers", run.workers},
                     {"host", host},
                     {"date", utcNow()}};
  if (!run.shard.empty()) provenance["shard"] = run.shard;
  if (!run.plugins.empty()) provenance["plugins"] = run.plugins;
  if (!run.merged_from.empty()) provenance["merged_from"] = run.merged_from;
  return {{"scenarios", scenarios}, {"total", total}, {"provenance", provenance}};
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n' || c == '\r') out.push_back(c);
    }
  }
  return out;
}

std::string junitXml(const BatchInputs& inputs, const Records& records) {
  std::ostringstream suites;
  int tests = 0, failures = 0;
  double time = 0;
  for (const BatchEntry& e : inputs.entries) {
    std::ostringstream cases;
    int n = 0, failed = 0;
    double t = 0;
    for (uint64_t seed : e.seeds) {
      const auto it = records.find({e.name, seed});
      if (it == records.end()) continue;
      const json& r = it->second;
      const double wall = r.at("wall_time_s").get<double>();
      ++n;
      t += wall;
      const std::string name = e.name + "[seed=" + std::to_string(seed) + "]";
      cases << "    <testcase classname=\"" << xmlEscaped(e.name) << "\" name=\"" << xmlEscaped(name) << "\" time=\""
            << wall << "\"";
      if (r.at("success").get<bool>()) {
        cases << "/>\n";
        continue;
      }
      ++failed;
      const json f = r.value("failure", json::object());
      const auto field = [&f](const char* name) { return f.is_object() ? f.value(name, "") : std::string(); };
      const std::string outcome = r.at("outcome").get<std::string>();
      std::string message = outcome;
      if (!field("message").empty()) {
        message += ": ";
        if (!field("stage").empty()) message += field("stage") + ": ";
        message += field("message");
      }
      std::string text = "layer: " + field("layer");
      text += "\nreason: " + field("reason");
      text += "\nstage: " + field("stage");
      text += "\nmessage: " + field("message");
      text += "\ndirectory: " + r.at("dir").get<std::string>();
      if (!field("stderr_tail").empty()) text += "\nstderr:\n" + field("stderr_tail");
      cases << ">\n      <failure type=\"" << xmlEscaped(outcome) << "\" message=\"" << xmlEscaped(message) << "\">"
            << xmlEscaped(text) << "</failure>\n    </testcase>\n";
    }
    tests += n;
    failures += failed;
    time += t;
    suites << "  <testsuite name=\"" << xmlEscaped(e.name) << "\" tests=\"" << n << "\" failures=\"" << failed
           << "\" errors=\"0\" skipped=\"0\" time=\"" << t << "\">\n"
           << cases.str() << "  </testsuite>\n";
  }
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"graspsim batch\" tests=\"" << tests
      << "\" failures=\"" << failures << "\" errors=\"0\" time=\"" << time << "\">\n"
      << suites.str() << "</testsuites>\n";
  return xml.str();
}

std::string formatted(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string percent(double fraction) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100 * fraction);
  return buf;
}

std::string summaryTable(const json& summary) {
  std::string table;
  char line[512];
  std::snprintf(line, sizeof line, "%-24s %6s %9s %8s %-17s %s\n", "scenario", "n", "successes", "rate",
                "95% interval", "outcomes");
  table += line;
  for (const json& s : summary.at("scenarios")) {
    std::string outcomes;
    for (const auto& [name, n] : s.at("outcomes").items()) {
      if (!outcomes.empty()) outcomes += ", ";
      outcomes += name + " " + std::to_string(n.get<int>());
    }
    const json& w = s.at("wilson95");
    const std::string interval = percent(w[0].get<double>()) + "-" + percent(w[1].get<double>());
    std::snprintf(line, sizeof line, "%-24s %6d %9d %8s %-17s %s\n", s.at("scenario").get<std::string>().c_str(),
                  s.at("n").get<int>(), s.at("successes").get<int>(), percent(s.at("rate").get<double>()).c_str(),
                  interval.c_str(), outcomes.c_str());
    table += line;
  }
  return table;
}

}  // namespace graspsim::results
