// Measures how the finger pads' contact parameters and the object's friction affect the grasp:
// episodes of the bundled scenario told the truth (--oracle) on seeds 1..N, first for each pad
// variant (success and slip in the gripper), then over a grid of friction and grip force.
//
//   build/bin/pad_contact_study [N=20]
//
// Each pad variant is the bundled gripper model with the pad class's solref/condim replaced,
// written to a temporary file that the scenario then points at.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "runner/run_episode.h"
#include "scenario/scenario.h"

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
  const std::string tuned = R"(<geom condim="4" friction="1.0 0.01 0.001" solref="0.002 1" solimp="0.95 0.99 0.001")";
  if (model.find(tuned) == std::string::npos) {
    std::fprintf(stderr, "pad_contact_study: the pad line of models/ur5e_gripper.xml changed\n");
    return 2;
  }
  const std::vector<Variant> variants = {
      {"tuned: condim 4, solref 0.002 1, solimp 0.95 0.99", tuned.c_str()},
      {"MuJoCo default solref/solimp, condim 4", R"(<geom condim="4" friction="1.0 0.01 0.001")"},
      {"MuJoCo default solref/solimp, condim 3", R"(<geom condim="3" friction="1.0 0.01 0.001")"},
  };
  const scenario::Scenario base = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  const fs::path dir = fs::temp_directory_path() / "graspsim_pad_study";
  fs::create_directories(dir);
  std::printf("%-50s %8s %14s %14s %14s\n", "pads", "success", "median slip", "max slip", "hold slip max");
  for (const Variant& v : variants) {
    std::string text = model;
    text.replace(text.find(tuned), tuned.size(), v.pad_geom);
    const fs::path file = dir / "gripper.xml";
    std::ofstream(file) << text;
    scenario::Scenario sc = base;
    sc.robot.model = file.string();
    int ok = 0;
    std::vector<double> slips;
    double hold_max = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      const runner::EpisodeResult r =
          runner::runEpisode(sc, seed, {.capture = false, .world = runner::WorldSource::kGroundTruth});
      ok += r.success();
      if (r.metrics.count("max_slip_m")) slips.push_back(r.metrics.at("max_slip_m"));
      if (r.metrics.count("hold_slip_m")) hold_max = std::max(hold_max, r.metrics.at("hold_slip_m"));
    }
    std::printf("%-50s %5d/%-2d %11.3f mm %11.3f mm %11.3f mm\n", v.name, ok, seeds, median(slips) * 1000,
                slips.empty() ? 0.0 : *std::max_element(slips.begin(), slips.end()) * 1000, hold_max * 1000);
  }
  fs::remove_all(dir);

  // Friction sweep on the bundled gripper: a 0.5 kg can (radius 30 mm, height 120 mm) at
  // friction mu squeezed with F per finger; friction can carry it when 2 mu F > m g.
  constexpr double kMass = 0.5, kG = 9.81;
  std::printf("\nfriction sweep, %d seeds each: mu, F per finger, 2 mu F / m g, outcomes, median slip\n", seeds);
  for (const double force : {5.0, 10.0, 20.0}) {
    for (const double mu : {0.05, 0.1, 0.2, 0.4, 1.0}) {
      scenario::Scenario sc = base;
      scenario::ObjectSpec& can = sc.objects[0];
      can.radius = common::Distribution::fixed(0.03);
      can.height = common::Distribution::fixed(0.12);
      can.mass = common::Distribution::fixed(kMass);
      can.friction = common::Distribution::fixed(mu);
      sc.gripper.grip_force = force;
      std::map<std::string, int> outcomes;
      std::vector<double> slips;
      for (int seed = 1; seed <= seeds; ++seed) {
        const runner::EpisodeResult r =
            runner::runEpisode(sc, seed, {.capture = false, .world = runner::WorldSource::kGroundTruth});
        ++outcomes[runner::outcomeName(r.outcome())];
        if (r.metrics.count("max_slip_m")) slips.push_back(r.metrics.at("max_slip_m"));
      }
      std::string text;
      for (const auto& [name, n] : outcomes) text += (text.empty() ? "" : ", ") + name + " " + std::to_string(n);
      std::printf("| %.2f | %.0f N | %.2f | %s | %.3f mm |\n", mu, force, 2 * mu * force / (kMass * kG), text.c_str(),
                  median(slips) * 1000);
    }
  }
  return 0;
}
