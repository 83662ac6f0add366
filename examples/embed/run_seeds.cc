// Runs seeds of a bundled scenario (or a scenario file) through graspsim's public API and prints
// one line per episode; the last episode's result.json goes to out/<scenario>/.
//
//   run_seeds [SCENARIO_OR_FILE] [FIRST-LAST] [--oracle] [--plugin FILE.so]...
//                                                 (default: pick_cylinder 1-3)
//
// Exit code: 0 every episode succeeded, 1 one failed, 2 bad input.
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <graspsim/graspsim.h>

int main(int argc, char** argv) {
  std::string which = argc > 1 ? argv[1] : "pick_cylinder";
  const std::string range = argc > 2 ? argv[2] : "1-3";
  bool oracle = false;
  std::vector<std::string> plugins;
  for (int i = 3; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--oracle") oracle = true;
    if (arg == "--plugin" && i + 1 < argc) plugins.push_back(argv[++i]);
  }
  const std::size_t dash = range.find('-');
  const uint64_t first = std::stoull(range.substr(0, dash));
  const uint64_t last = dash == std::string::npos ? first : std::stoull(range.substr(dash + 1));
  try {
    // Before the scenario: it may name what a plugin registers.
    for (const std::string& p : plugins) {
      const graspsim::PluginInfo& info = graspsim::loadPlugin(p);
      for (const std::string& name : info.names) std::cout << "plugin " << info.file << ": " << name << "\n";
    }
    // A bare name is a bundled scenario, from the installed share/graspsim.
    const std::string file = which.find('/') == std::string::npos && which.find(".yaml") == std::string::npos
                                 ? graspsim::bundledScenario(which)
                                 : which;
    const graspsim::Scenario scenario = graspsim::loadScenario(file);
    std::cout << "graspsim " << graspsim::version() << " (headers " << GRASPSIM_VERSION_STRING << "), data "
              << graspsim::dataDir() << "\n";
    int failures = 0;
    for (uint64_t seed = first; seed <= last; ++seed) {
      graspsim::RunOptions options;
      options.oracle = oracle;
      if (seed == last) options.out_dir = "out/" + scenario.name();
      const graspsim::EpisodeResult r = graspsim::runEpisode(scenario, seed, options);
      std::cout << scenario.name() << " seed " << seed << ": " << r.outcomeName();
      if (r.failure) {
        std::cout << " (" << r.failure->layer << ": " << r.failure->reason << " at '" << r.failure->stage << "')";
      }
      if (r.metrics.count("lift_height_m")) std::cout << ", lift " << r.metrics.at("lift_height_m") * 1000 << " mm";
      std::cout << "\n";
      failures += r.success() ? 0 : 1;
    }
    return failures == 0 ? 0 : 1;
  } catch (const graspsim::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
