// The public API (include/graspsim/) over the internal folders.
#include <dlfcn.h>

#include <array>
#include <filesystem>
#include <string_view>
#include <utility>

#include <graspsim/graspsim.h>

#include "api/episode_files.h"
#include "runner/episode.h"
#include "runner/extensions.h"
#include "runner/run_episode.h"
#include "runner/task_builder.h"
#include "scenario/perception_checks.h"
#include "scenario/sample.h"
#include "scenario/scenario.h"
#include "sim/scene.h"

namespace graspsim {

namespace fs = std::filesystem;

namespace {

// The public outcomes are the runner's, in its order and by its names.
constexpr std::array<std::pair<Outcome, std::string_view>, 15> kPublicOutcomes{{
    {Outcome::kSuccess, "success"},
    {Outcome::kPerceptionMiss, "perception_miss"},
    {Outcome::kNoGrasp, "no_grasp"},
    {Outcome::kMissedGrasp, "missed_grasp"},
    {Outcome::kSlipped, "slipped"},
    {Outcome::kDropped, "dropped"},
    {Outcome::kCollision, "collision"},
    {Outcome::kIkFailed, "ik_failed"},
    {Outcome::kPlanningFailed, "planning_failed"},
    {Outcome::kDiverged, "diverged"},
    {Outcome::kTimeout, "timeout"},
    {Outcome::kPlaceFailed, "place_failed"},
    {Outcome::kPluginError, "plugin_error"},
    {Outcome::kNotLifted, "not_lifted"},
    {Outcome::kOverloaded, "overloaded"},
}};
constexpr bool sameOutcomes() {
  if (kPublicOutcomes.size() != runner::kOutcomeNames.size()) return false;
  for (std::size_t i = 0; i < kPublicOutcomes.size(); ++i) {
    if (static_cast<std::size_t>(kPublicOutcomes[i].first) != i ||
        static_cast<std::size_t>(runner::kOutcomeNames[i].first) != i ||
        kPublicOutcomes[i].second != std::string_view(runner::kOutcomeNames[i].second)) {
      return false;
    }
  }
  return true;
}
static_assert(sameOutcomes(), "graspsim::Outcome must list runner::EpisodeOutcome's values in order");

// Runs `body`, turning the bad input only running finds into InputError.
template <class Body>
auto asInputErrors(Body&& body) {
  try {
    return body();
  } catch (const scenario::SampleError& e) {
    throw InputError({e.what()});
  } catch (const sim::SceneError& e) {
    throw InputError({e.what()});
  } catch (const runner::TaskBuildError& e) {
    throw InputError({e.what()});
  } catch (const std::invalid_argument& e) {
    throw InputError({e.what()});
  }
}

// The file this code was loaded from: libgraspsim.so, or a program linked without it.
fs::path ownFile() {
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&dataDir), &info) != 0 && info.dli_fname != nullptr &&
      std::string_view(info.dli_fname).find("libgraspsim") != std::string_view::npos) {
    return fs::canonical(info.dli_fname);
  }
  return fs::canonical("/proc/self/exe");
}

}  // namespace

struct Scenario::Data {
  scenario::Scenario scenario;
};

const std::string& Scenario::name() const { return data_->scenario.name; }
const std::string& Scenario::file() const { return data_->scenario.file; }
const std::string& Scenario::target() const { return data_->scenario.task.target; }
std::string Scenario::taskType() const { return scenario::taskTypeName(data_->scenario.task.type); }
uint64_t Scenario::seed() const { return data_->scenario.seed; }
const std::vector<std::string>& Scenario::warnings() const { return data_->scenario.warnings; }

Scenario loadScenario(const std::string& path) {
  scenario::Scenario loaded;
  try {
    loaded = scenario::loadScenario(path);
  } catch (const scenario::ScenarioError& e) {
    throw InputError(e.errors());
  }
  if (std::vector<std::string> errors = runner::extensionNameErrors(loaded); !errors.empty()) {
    throw InputError(std::move(errors));
  }
  return Scenario(std::make_shared<const Scenario::Data>(Scenario::Data{std::move(loaded)}));
}

// lib/libgraspsim.so or bin/PROGRAM -> share/graspsim: the same in an installed prefix and in
// the build tree (whose share/graspsim links to the source tree's folders).
std::string dataDir() { return (ownFile().parent_path().parent_path() / "share" / "graspsim").string(); }

std::string bundledScenario(const std::string& name) {
  const fs::path dir = fs::path(dataDir()) / "scenarios";
  const fs::path file = dir / (name + ".yaml");
  if (fs::is_regular_file(file)) return file.string();
  std::string known;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".yaml") known += (known.empty() ? "" : ", ") + entry.path().stem().string();
  }
  throw InputError({file.string() + ": error: no bundled scenario '" + name + "'" +
                    (known.empty() ? " (no scenarios in " + dir.string() + ")" : "; bundled are: " + known)});
}

const char* outcomeName(Outcome outcome) { return kPublicOutcomes[static_cast<std::size_t>(outcome)].second.data(); }

EpisodeResult runEpisode(const Scenario& scenario, uint64_t seed, const RunOptions& options) {
  const scenario::Scenario* chosen = &scenario.data().scenario;
  std::optional<scenario::Scenario> with_observers;  // the scenario's, and the options'
  if (!options.observers.empty()) {
    with_observers = *chosen;
    for (const std::string& name : options.observers) with_observers->observers.push_back({name, {}});
    chosen = &*with_observers;
    if (const std::vector<std::string> errors = runner::extensionNameErrors(*chosen); !errors.empty())
      throw InputError(errors);
  }
  const scenario::Scenario& sc = *chosen;
  if (!options.oracle) {
    if (const std::vector<std::string> errors = scenario::targetPerceptionErrors(sc); !errors.empty())
      throw InputError(errors);
  }
  const runner::WorldSource world = options.oracle ? runner::WorldSource::kGroundTruth : runner::WorldSource::kPerception;
  std::vector<std::string> warnings;
  const runner::EpisodeResult r = asInputErrors([&] {
    if (options.out_dir.empty()) return runner::runEpisode(sc, seed, {.capture = false, .world = world});
    const api::EpisodeFiles files{options.out_dir, options.images ? api::Which::kAll : api::Which::kNone,
                                  options.record_every};
    return api::runEpisodeInto(sc, seed, world, files, warnings);
  });
  EpisodeResult out;
  out.scenario = r.scenario;
  out.seed = r.seed;
  out.outcome = static_cast<Outcome>(r.outcome());
  if (r.failure) {
    out.failure = FailureCause{runner::layerName(r.failure->layer()), runner::reasonName(r.failure->reason),
                               r.failure->stage, r.failure->message};
  }
  out.sim_time_s = r.sim_time_s;
  out.wall_time_s = r.wall_time_s;
  out.metrics = r.metrics;
  out.plugins = r.plugins;
  out.notes = r.model_notes;
  out.notes.insert(out.notes.end(), warnings.begin(), warnings.end());
  out.json_ = api::resultJsonText(r);
  return out;
}

}  // namespace graspsim
