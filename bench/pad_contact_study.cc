// Measures how the finger pads' contact parameters affect slip: the oracle pick of the bundled
// scenario on seeds 1..N for each pad variant, reporting success and slip in the gripper.
//
//   build/bin/pad_contact_study [N=20]
//
// Each variant is the bundled gripper model with the pad class's solref/condim replaced, written
// to a temporary file that the scenario then points at.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/scenario.h"
#include "runner/episode.h"

namespace {

namespace fs = std::filesystem;
using namespace graspsim;

struct Variant {
  const char* name;
  const char* pad_geom;  // the <geom .../> line of the pad default class
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 20;
  std::ifstream in("models/ur5e_gripper.xml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string model = ss.str();
  const std::string tuned =
      R"(<geom condim="4" friction="1.0 0.01 0.001" solref="0.002 1" solimp="0.95 0.99 0.001")";
  if (model.find(tuned) == std::string::npos) {
    std::fprintf(stderr, "pad_contact_study: the pad line of models/ur5e_gripper.xml changed\n");
    return 2;
  }
  const std::vector<Variant> variants = {
      {"tuned: condim 4, solref 0.002 1, solimp 0.95 0.99", tuned.c_str()},
      {"MuJoCo default solref/solimp, condim 4", R"(<geom condim="4" friction="1.0 0.01 0.001")"},
      {"MuJoCo default solref/solimp, condim 3", R"(<geom condim="3" friction="1.0 0.01 0.001")"},
  };
  const sim::Scenario base = sim::loadScenario("scenarios/pick_cylinder.yaml");
  const fs::path dir = fs::temp_directory_path() / "graspsim_pad_study";
  fs::create_directories(dir);
  std::printf("%-50s %8s %14s %14s %14s\n", "pads", "success", "median slip", "max slip", "hold slip max");
  for (const Variant& v : variants) {
    std::string text = model;
    text.replace(text.find(tuned), tuned.size(), v.pad_geom);
    const fs::path file = dir / "gripper.xml";
    std::ofstream(file) << text;
    sim::Scenario sc = base;
    sc.robot.model = file.string();
    int ok = 0;
    std::vector<double> slips;
    double hold_max = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const runner::EpisodeResult r = runner::runEpisode(sc, seed, {.capture = false, .world = runner::WorldSource::kGroundTruth});
      ok += r.success();
      if (r.metrics.count("max_slip_m")) slips.push_back(r.metrics.at("max_slip_m"));
      if (r.metrics.count("hold_slip_m")) hold_max = std::max(hold_max, r.metrics.at("hold_slip_m"));
    }
    std::printf("%-50s %5d/%-2d %11.3f mm %11.3f mm %11.3f mm\n", v.name, ok, seeds,
                median(slips) * 1000, slips.empty() ? 0.0 : *std::max_element(slips.begin(), slips.end()) * 1000,
                hold_max * 1000);
  }
  fs::remove_all(dir);
  return 0;
}
