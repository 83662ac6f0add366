#include "results/report.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "results/stats.h"

namespace graspsim::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::size_t kMaxFailureRows = 1000;  // beyond: episodes.jsonl has them
constexpr std::size_t kMaxThumbnails = 300;    // ~15 kB each keeps the report a few MB
constexpr std::uintmax_t kMaxThumbnailBytes = 200 * 1024;
constexpr std::size_t kMaxKeyframeSheets = 100;  // ~150 kB each
constexpr std::uintmax_t kMaxKeyframeBytes = 400 * 1024;

// Colours by outcome and by layer; fixed, so that reports of different batches compare.
std::string outcomeColour(const std::string& outcome) {
  static const std::map<std::string, std::string> colours = {
      {"success", "#2e7d32"},         {"perception_miss", "#8e24aa"}, {"no_grasp", "#ba68c8"},
      {"missed_grasp", "#ef6c00"},    {"slipped", "#ffa726"},         {"dropped", "#d84315"},
      {"collision", "#c62828"},       {"ik_failed", "#1565c0"},       {"planning_failed", "#42a5f5"},
      {"diverged", "#6d4c41"},        {"timeout", "#757575"},         {"place_failed", "#f9a825"},
      {"plugin_error", "#00838f"},    {"not_lifted", "#ffcc80"},      {"overloaded", "#ad1457"},
      {"crashed", "#000000"},         {"hung", "#424242"},            {"error", "#9e9e9e"}};
  const auto it = colours.find(outcome);
  return it != colours.end() ? it->second : "#bdbdbd";
}

std::string layerColour(const std::string& layer) {
  static const std::map<std::string, std::string> colours = {
      {"perception", "#8e24aa"}, {"grasp", "#ba68c8"},   {"ik", "#1565c0"},  {"planning", "#42a5f5"},
      {"control", "#c62828"},    {"physics", "#ef6c00"}, {"budget", "#757575"}, {"observer", "#00897b"},
      {"process", "#000000"}};
  const auto it = colours.find(layer);
  return it != colours.end() ? it->second : "#bdbdbd";
}

// The rate as a dot on a 0-100% scale with its Wilson interval as a bar.
std::string intervalSvg(double rate, double lo, double hi) {
  const double w = 200, x0 = 4, span = w - 8;
  const auto x = [&](double p) { return formatted("%.1f", x0 + span * p); };
  std::ostringstream s;
  s << "<svg class=\"bar\" width=\"" << w << "\" height=\"20\" role=\"img\"><title>" << percent(rate) << ", 95% "
    << percent(lo) << " to " << percent(hi) << "</title>"
    << "<line x1=\"" << x(0) << "\" y1=\"10\" x2=\"" << x(1) << "\" y2=\"10\" stroke=\"#ccc\"/>";
  for (double t : {0.0, 0.5, 1.0}) s << "<line x1=\"" << x(t) << "\" y1=\"5\" x2=\"" << x(t) << "\" y2=\"15\" stroke=\"#ccc\"/>";
  s << "<rect x=\"" << x(lo) << "\" y=\"5\" width=\"" << formatted("%.1f", std::max(1.0, span * (hi - lo)))
    << "\" height=\"10\" fill=\"#90caf9\"/><circle cx=\"" << x(rate) << "\" cy=\"10\" r=\"4\" fill=\"#0d47a1\"/></svg>";
  return s.str();
}

// A bar of `width` pixels split by counts (each part titled "name: count").
std::string stackedSvg(const json& counts, std::string (*colour)(const std::string&), int width = 240) {
  int total = 0;
  for (const auto& [name, n] : counts.items()) total += n.get<int>();
  std::ostringstream s;
  s << "<svg class=\"bar\" width=\"" << width << "\" height=\"20\" role=\"img\">";
  if (total == 0) s << "<rect x=\"0\" y=\"4\" width=\"" << width << "\" height=\"12\" fill=\"#eee\"/>";
  double x = 0;
  for (const auto& [name, n] : counts.items()) {
    const double w = static_cast<double>(width) * n.get<int>() / std::max(1, total);
    s << "<rect x=\"" << formatted("%.2f", x) << "\" y=\"4\" width=\"" << formatted("%.2f", w) << "\" height=\"12\" fill=\""
      << colour(name) << "\"><title>" << xmlEscaped(name) << ": " << n.get<int>() << "</title></rect>";
    x += w;
  }
  s << "</svg>";
  return s.str();
}

std::string legend(const char* title, const std::vector<std::string>& names,
                   std::string (*colour)(const std::string&)) {
  std::ostringstream s;
  s << "<p class=\"legend\">" << title << ": ";
  for (const std::string& n : names)
    s << "<span><i style=\"background:" << colour(n) << "\"></i>" << xmlEscaped(n) << "</span> ";
  s << "</p>";
  return s.str();
}

// Histogram of the episodes' wall times with the p50 and p95 marked.
std::string histogramSvg(std::vector<double> values) {
  const int W = 640, H = 180, left = 40, bottom = 30, bins = 24;
  std::ostringstream s;
  s << "<svg width=\"" << W << "\" height=\"" << H << "\" role=\"img\">";
  if (values.empty()) return s.str() + "<text x=\"10\" y=\"20\">no episodes</text></svg>";
  std::sort(values.begin(), values.end());
  const double hi = std::max(values.back() * 1.02, 1e-3);
  std::vector<int> counts(bins, 0);
  for (double v : values) ++counts[std::min(bins - 1, static_cast<int>(v / hi * bins))];
  const int peak = *std::max_element(counts.begin(), counts.end());
  const double bw = static_cast<double>(W - left - 10) / bins, plot_h = H - bottom - 10;
  for (int b = 0; b < bins; ++b) {
    const double h = plot_h * counts[b] / std::max(1, peak);
    s << "<rect x=\"" << formatted("%.1f", left + b * bw) << "\" y=\"" << formatted("%.1f", 10 + plot_h - h) << "\" width=\""
      << formatted("%.1f", bw - 1) << "\" height=\"" << formatted("%.1f", h) << "\" fill=\"#64b5f6\"><title>"
      << formatted("%.2f", hi * b / bins) << "-" << formatted("%.2f s", hi * (b + 1) / bins) << ": " << counts[b]
      << "</title></rect>";
  }
  const double y_axis = 10 + plot_h;
  s << "<line x1=\"" << left << "\" y1=\"" << y_axis << "\" x2=\"" << W - 10 << "\" y2=\"" << y_axis
    << "\" stroke=\"#333\"/>";
  for (int t = 0; t <= 4; ++t) {
    const double x = left + (W - left - 10) * t / 4.0;
    s << "<text x=\"" << formatted("%.1f", x) << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">"
      << formatted("%.2f s", hi * t / 4) << "</text>";
  }
  s << "<text x=\"" << left - 6 << "\" y=\"18\" text-anchor=\"end\">" << peak << "</text>"
    << "<text x=\"" << left - 6 << "\" y=\"" << y_axis << "\" text-anchor=\"end\">0</text>";
  for (const auto& [q, name] : {std::pair{0.5, "p50"}, std::pair{0.95, "p95"}}) {
    const double v = quantile(values, q), x = left + (W - left - 10) * v / hi;
    s << "<line x1=\"" << formatted("%.1f", x) << "\" y1=\"10\" x2=\"" << formatted("%.1f", x) << "\" y2=\"" << y_axis
      << "\" stroke=\"#d32f2f\" stroke-dasharray=\"4 3\"/><text x=\"" << formatted("%.1f", x > W - 90 ? x - 3 : x + 3)
      << "\" y=\"" << (q < 0.9 ? 22 : 36) << "\" fill=\"#d32f2f\" text-anchor=\"" << (x > W - 90 ? "end" : "start") << "\">"
      << name << " " << formatted("%.2f s", v) << "</text>";
  }
  s << "</svg>";
  return s.str();
}

std::string base64(const std::string& bytes) {
  std::string out(4 * ((bytes.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(out.data()),
                                reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<int>(bytes.size()));
  out.resize(static_cast<std::size_t>(std::max(0, n)));
  return out;
}

// An href for a relative path: every byte but unreserved characters and '/' percent-encoded.
std::string href(const fs::path& relative) {
  std::string out;
  for (const unsigned char c : relative.generic_string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
      out.push_back(static_cast<char>(c));
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

// The thumbnail of an episode's first capture with its overlay (thumb.jpg, written by the
// worker when the episode kept its images) as an <img> with a data URI, or a note.
std::string embeddedJpeg(const fs::path& file, std::uintmax_t max_bytes, const char* css_class, const char* alt) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || size == 0 || size > max_bytes) return "";
  std::ifstream in(file, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return std::string("<img class=\"") + css_class + "\" alt=\"" + alt + "\" src=\"data:image/jpeg;base64," +
         base64(bytes.str()) + "\">";
}

std::string thumbnail(const fs::path& episode_dir) {
  const std::string img = embeddedJpeg(episode_dir / "thumb.jpg", kMaxThumbnailBytes, "thumb",
                                       "first capture with perception's overlay");
  return img.empty() ? "<span class=\"dim\">no image</span>" : img;
}

// A recorded failure's keyframe sheet (keyframes.jpg, embedded while `embed`) and a link to
// its video (video.mp4, written by the worker under --record), or nothing.
std::string recordingCell(const fs::path& episode_dir, const std::string& link, bool embed) {
  std::string out;
  const std::string img =
      embed ? embeddedJpeg(episode_dir / "keyframes.jpg", kMaxKeyframeBytes, "keys",
                           "keyframes: each stage's start and the end")
            : "";
  if (!img.empty()) {
    // Bounded on the page whatever the number of stages (three attempts: 21 tiles); the full
    // sheet is the file, one click away.
    out += "<a href=\"" + link + "/keyframes.jpg\" title=\"the full keyframe sheet\">" + img + "</a>";
  } else if (fs::exists(episode_dir / "keyframes.jpg")) {
    out += "<a href=\"" + link + "/keyframes.jpg\">keyframes</a> ";
  }
  if (fs::exists(episode_dir / "video.mp4")) out += "<br><a href=\"" + link + "/video.mp4\">video</a>";
  if (fs::exists(episode_dir / "recording")) {
    out += " <span class=\"dim\">(replay: <code>graspsim replay " + xmlEscaped(link) + "</code>)</span>";
  }
  return out.empty() ? "<span class=\"dim\">not recorded</span>" : out;
}

// What the episode's failure was, as `graspsim run --explain` says it, and how its attempts
// ended.
std::string explainHtml(const json& r) {
  const json f = r.value("failure", json::object());
  const auto field = [&f](const char* name) { return f.is_object() ? f.value(name, "") : std::string(); };
  std::ostringstream s;
  s << "<b>" << xmlEscaped(field("reason")) << "</b>";
  if (!field("stage").empty()) s << " at <code>" << xmlEscaped(field("stage")) << "</code>";
  s << ": " << xmlEscaped(field("message"));
  const json attempts = r.value("attempts", json::array());
  if (attempts.size() > 1) {
    s << "<br><span class=\"dim\">" << attempts.size() << " attempts:";
    for (const json& a : attempts) s << " " << xmlEscaped(a.value("outcome", "?"));
    s << "</span>";
  }
  if (!field("stderr_tail").empty())
    s << "<details><summary>stderr</summary><pre>" << xmlEscaped(field("stderr_tail")) << "</pre></details>";
  return s.str();
}

const char* kStyle = R"(
body { font: 14px/1.4 system-ui, sans-serif; margin: 24px; color: #212121; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 17px; margin-top: 28px; }
table { border-collapse: collapse; } th, td { padding: 4px 8px; border-bottom: 1px solid #e0e0e0;
  text-align: left; vertical-align: top; } th { background: #f5f5f5; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.dim { color: #757575; } .prov { color: #616161; } code { font-size: 12px; }
svg text { font-size: 11px; fill: #424242; } svg.bar { vertical-align: middle; }
.legend span { margin-right: 10px; white-space: nowrap; } .legend i { display: inline-block; width: 10px;
  height: 10px; margin-right: 4px; vertical-align: middle; }
img.thumb { width: 240px; border: 1px solid #ccc; } img.keys { max-width: 480px; max-height: 270px; object-fit: contain; object-position: left top; border: 1px solid #ccc; } pre { max-width: 600px; overflow: auto; font-size: 11px; }
)";

// The median compute per phase and per task stage, a column per scenario.
std::string computeTable(const json& summary) {
  std::ostringstream h;
  h << "<h2>Compute per phase and per stage (median ms)</h2>\n<table><tr><th>phase or stage</th>";
  std::vector<std::string> rows;  // phases first, in the episode's order, then stages as planned
  for (const char* phase : {"build", "perceive", "plan", "control", "total"}) rows.push_back(phase);
  std::vector<std::map<std::string, double>> columns;
  for (const json& s : summary.at("scenarios")) {
    h << "<th>" << xmlEscaped(s.at("scenario").get<std::string>()) << "</th>";
    std::map<std::string, double> col;
    const json phases = s.value("compute_ms_p50", json::object()),
               stages = s.value("stage_compute_ms_p50", json::array());
    for (const auto& [phase, ms] : phases.items()) col[phase] = ms.get<double>();
    for (const json& st : stages) {
      const std::string name = "stage: " + st.at("stage").get<std::string>();
      col[name] = st.at("ms").get<double>();
      if (std::find(rows.begin(), rows.end(), name) == rows.end()) rows.push_back(name);
    }
    columns.push_back(std::move(col));
  }
  h << "</tr>\n";
  for (const std::string& row : rows) {
    h << "<tr><td><code>" << xmlEscaped(row) << "</code></td>";
    for (const auto& col : columns) {
      const auto it = col.find(row);
      h << "<td class=\"num\">" << (it != col.end() ? formatted("%.2f", it->second) : "") << "</td>";
    }
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

}  // namespace

std::string htmlReport(const json& summary, const Records& records, const fs::path& batch_dir,
                       const fs::path& report_file) {
  const json& total = summary.at("total");
  const json& prov = summary.at("provenance");
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>graspsim batch: "
    << total.at("n").get<int>() << " episodes</title><style>" << kStyle << "</style></head><body>\n";
  h << "<h1>graspsim batch report</h1>\n<p class=\"prov\">graspsim "
    << xmlEscaped(prov.value("graspsim_version", "?")) << " (commit " << xmlEscaped(prov.value("git_commit", "?"))
    << "), MuJoCo " << xmlEscaped(prov.value("mujoco_version", "?")) << ", " << prov.value("workers", 0)
    << " workers on " << xmlEscaped(prov.value("host", "?")) << ", " << xmlEscaped(prov.value("date", "?"))
    << "</p>\n";
  const json& tw = total.at("wilson95");
  h << "<p><b>" << total.at("successes").get<int>() << " of " << total.at("n").get<int>() << " succeeded</b> ("
    << percent(total.at("rate").get<double>()) << ", 95% interval " << percent(tw[0].get<double>()) << " to "
    << percent(tw[1].get<double>()) << "); wall time per episode p50 "
    << formatted("%.2f s", total.at("wall_time_s").at("p50").get<double>()) << ", p95 "
    << formatted("%.2f s", total.at("wall_time_s").at("p95").get<double>()) << ".</p>\n";

  // Per-scenario rates, outcomes and failure layers.
  std::set<std::string> outcomes, layers;
  h << "<h2>Success rates</h2>\n<table><tr><th>scenario</th><th>n</th><th>successes</th><th>rate</th>"
    << "<th>95% Wilson interval (0 to 100%)</th><th>outcomes</th><th>failure layers</th></tr>\n";
  for (const json& s : summary.at("scenarios")) {
    const json& w = s.at("wilson95");
    for (const auto& [o, n] : s.at("outcomes").items()) outcomes.insert(o);
    for (const auto& [l, n] : s.at("failure_layers").items()) layers.insert(l);
    h << "<tr><td>" << xmlEscaped(s.at("scenario").get<std::string>()) << "<br><span class=\"dim\">seeds "
      << xmlEscaped(s.value("seeds", "")) << "</span></td><td class=\"num\">" << s.at("n").get<int>()
      << "</td><td class=\"num\">" << s.at("successes").get<int>() << "</td><td class=\"num\">"
      << percent(s.at("rate").get<double>()) << "</td><td>"
      << intervalSvg(s.at("rate").get<double>(), w[0].get<double>(), w[1].get<double>()) << " "
      << percent(w[0].get<double>()) << " to " << percent(w[1].get<double>()) << "</td><td>"
      << stackedSvg(s.at("outcomes"), outcomeColour) << "</td><td>"
      << stackedSvg(s.at("failure_layers"), layerColour, 160) << "</td></tr>\n";
  }
  h << "</table>\n"
    << legend("outcomes", {outcomes.begin(), outcomes.end()}, outcomeColour)
    << legend("failure layers", {layers.begin(), layers.end()}, layerColour);

  // Times.
  std::vector<double> wall;
  for (const auto& [k, r] : records) wall.push_back(r.at("wall_time_s").get<double>());
  h << "<h2>Wall time per episode</h2>\n" << histogramSvg(wall) << "\n";
  h << computeTable(summary);

  // Failures, in scenario and seed order.
  std::vector<const json*> failures;
  for (const auto& [k, r] : records)
    if (!r.at("success").get<bool>()) failures.push_back(&r);
  h << "<h2>Failures (" << failures.size() << ")</h2>\n";
  if (failures.empty()) h << "<p>None.</p>\n";
  if (failures.size() > kMaxFailureRows)
    h << "<p class=\"dim\">The first " << kMaxFailureRows << " are listed; episodes.jsonl holds them all.</p>\n";
  if (!failures.empty())
    h << "<table><tr><th>scenario</th><th>seed</th><th>outcome</th><th>layer</th><th>cause</th>"
      << "<th>first capture</th><th>recording</th></tr>\n";
  const fs::path report_dir = fs::absolute(report_file).parent_path();
  for (std::size_t i = 0; i < std::min(failures.size(), kMaxFailureRows); ++i) {
    const json& r = *failures[i];
    const fs::path dir = fs::absolute(batch_dir) / r.at("dir").get<std::string>();
    const std::string outcome = r.at("outcome").get<std::string>();
    const json f = r.value("failure", json::object());
    const std::string link = href(dir.lexically_relative(report_dir));
    h << "<tr><td>" << xmlEscaped(r.at("scenario").get<std::string>()) << "</td><td class=\"num\"><a href=\""
      << link << "/\">" << r.at("seed").get<uint64_t>()
      << "</a></td><td><i style=\"display:inline-block;width:10px;height:10px;background:" << outcomeColour(outcome)
      << "\"></i> " << xmlEscaped(outcome) << "</td><td>"
      << xmlEscaped(f.is_object() ? f.value("layer", "") : std::string()) << "</td><td>" << explainHtml(r)
      << "</td><td>" << (i < kMaxThumbnails ? thumbnail(dir) : "<span class=\"dim\">(not embedded)</span>")
      << "</td><td>" << recordingCell(dir, link, i < kMaxKeyframeSheets) << "</td></tr>\n";
  }
  if (!failures.empty()) h << "</table>\n";
  h << "</body></html>\n";
  return h.str();
}

}  // namespace graspsim::results
