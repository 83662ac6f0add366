#include "results/outputs.h"

#include <fstream>
#include <stdexcept>
#include <vector>

#include "results/compare.h"
#include "results/report.h"

namespace graspsim::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void writeFile(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw std::runtime_error(file.string() + ": error: cannot write");
  }
  fs::rename(tmp, file);  // a reader never sees half a summary
}

}  // namespace

json writeResults(const suite::BatchInputs& inputs, const Records& records, const RunInfo& run, const fs::path& out,
                  const OutputFiles& files) {
  const json summary = summarise(inputs, records, run);
  writeFile(out / "summary.json", summary.dump(2) + "\n");
  if (!files.junit.empty()) writeFile(files.junit, junitXml(inputs, records));
  const fs::path html = files.html.empty() ? out / "report.html" : fs::path(files.html);
  writeFile(html, htmlReport(summary, records, out, html));
  if (!files.baseline.empty()) {
    std::vector<json> listed;  // the records of the listed entries, by scenario and seed
    for (const suite::BatchEntry& e : inputs.entries) {
      for (uint64_t seed : e.seeds) {
        const auto it = records.find({e.name, seed});
        if (it != records.end()) listed.push_back(it->second);
      }
    }
    writeFile(files.baseline, baselineText(baselineOf(summary, listed, files.baseline)));
  }
  return summary;
}

}  // namespace graspsim::results
