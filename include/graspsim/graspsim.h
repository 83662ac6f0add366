// graspsim's public API: what a program or a plugin outside this repository may rely on
// (docs/api.md). Everything else in the source tree is internal and is not installed.
//
//   #include <graspsim/graspsim.h>
//   graspsim::Scenario scenario = graspsim::loadScenario(graspsim::bundledScenario("pick_cylinder"));
//   graspsim::RunOptions options;
//   options.out_dir = "out/seed7";                 // result.json and the images, as `graspsim run`
//   graspsim::EpisodeResult r = graspsim::runEpisode(scenario, 7, options);
//   std::cout << r.outcomeName() << "\n";      // "success"; r.toJson() is result.json
//
// While graspsim is 0.x a minor version may change this API; each such change is in docs/api.md.
#pragma once

#include <graspsim/episode.h>
#include <graspsim/errors.h>
#include <graspsim/observer.h>
#include <graspsim/perception.h>
#include <graspsim/plugin.h>
#include <graspsim/registry.h>
#include <graspsim/scenario.h>
#include <graspsim/stage.h>
#include <graspsim/version.h>
