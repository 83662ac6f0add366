#include "cli/plan_command.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <optional>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "api/json_file.h"
#include "cli/errors.h"
#include "common/seeds.h"
#include "planner/arm_ik.h"
#include "planner/collision_checker.h"
#include "planner/dls_ik.h"
#include "planner/kinematics.h"
#include "planner/motion_planner.h"
#include "planner/planning_scene.h"
#include "planner/robot_model.h"
#include "scenario/scenario.h"

namespace graspsim::cli {
namespace {

using Clock = std::chrono::steady_clock;
using planner::ArmVector;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

double usSince(Clock::time_point t) { return std::chrono::duration<double, std::micro>(Clock::now() - t).count(); }

struct CheckTiming {
  double mean_us = 0.0;         // one validity check
  double valid_fraction = 0.0;  // of uniformly random configurations
};

CheckTiming timeCollisionChecks(const planner::CollisionChecker& checker, std::mt19937_64& rng) {
  constexpr int kChecks = 20000;
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::vector<ArmVector> qs(kChecks, ArmVector(checker.scene().armDof()));
  for (ArmVector& q : qs) {
    for (int i = 0; i < q.size(); ++i) q[i] = angle(rng);
  }
  const Clock::time_point t = Clock::now();
  int valid = 0;
  for (const ArmVector& q : qs) valid += checker.isValid(q);
  return {usSince(t) / kChecks, static_cast<double>(valid) / kChecks};
}

nlohmann::json ikStatistics(const std::shared_ptr<const sim::Scene>& scene,
                            const std::vector<ArmVector>& goals, const ArmVector& home, uint64_t seed) {
  const planner::RobotModel model = planner::RobotModel::fromMujoco(*scene);
  // What the planner uses: analytic where UR-type, else numeric with restarts.
  const planner::ArmIk analytic(model, common::deriveSeed(seed, common::SeedStream::kPlanIkStarts, 1));
  const planner::DlsIk numeric(model);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPlanIkStarts, 0));
  std::vector<double> analytic_us, numeric_us;
  int solutions = 0, generating_found = 0, converged = 0;
  for (const ArmVector& q : goals) {
    const Eigen::Isometry3d X_WT = planner::tcpPose(model, q);
    Clock::time_point t = Clock::now();
    const planner::IkSolutions sol = analytic.solveTcp(X_WT, q);
    analytic_us.push_back(usSince(t));
    solutions += sol.count;
    for (int k = 0; k < sol.count; ++k) {
      if ((sol.q[k] - q).cwiseAbs().maxCoeff() < 1e-6) {
        ++generating_found;
        break;
      }
    }
    t = Clock::now();
    converged += numeric.solve(X_WT, home, rng).ok;
    numeric_us.push_back(usSince(t));
  }
  const double n = std::max<size_t>(goals.size(), 1);
  return {{"poses", goals.size()},
          {"analytic", {{"kind", analytic.kind()}, {"mean_solutions", solutions / n}, {"generating_found", generating_found},
                        {"median_us", percentile(analytic_us, 0.5)}}},
          {"numeric", {{"converged", converged}, {"success_rate", converged / n},
                       {"median_us", percentile(numeric_us, 0.5)}, {"seed", "home"}}}};
}

}  // namespace

int planCommand(const PlanArgs& args) {
  const std::optional<scenario::Scenario> loaded = loadScenarioOrReport(args.scenario);
  if (!loaded) return kExitBadInput;
  const scenario::Scenario& scenario = *loaded;
  if (args.queries < 1) {
    std::cerr << "graspsim plan: error: --queries must be at least 1\n";
    return kExitBadInput;
  }
  const uint64_t seed = args.seed.value_or(scenario.seed);
  std::optional<planner::PlanningScene> planning;
  if (!reportRunErrors([&] { planning.emplace(scenario, scenario::sample(scenario, seed).objects); })) {
    return kExitBadInput;
  }
  planner::CollisionChecker checker(std::move(*planning));
  const std::shared_ptr<const sim::Scene>& scene = checker.planningScene().modelPtr();
  planner::MotionPlanner motion_planner(checker);
  std::mt19937_64 rng(common::deriveSeed(seed, common::SeedStream::kPlanQueries, 0));
  std::vector<ArmVector> q;
  try {
    q = planner::sampleValidConfigurations(checker, 2 * args.queries, rng);
  } catch (const planner::NoValidConfiguration& e) {
    std::cerr << scenario.file << ": error: " << e.what() << "\n";
    return kExitBadInput;
  }

  std::vector<double> ms;
  std::map<std::string, int> statuses;
  int solved = 0;
  for (int k = 0; k < args.queries; ++k) {
    planner::PlannerOptions opt;
    opt.planner = args.planner;
    opt.time_budget_s = args.time_budget_s;
    opt.seed = common::deriveSeed(seed, common::SeedStream::kMotionQuery, static_cast<uint64_t>(k));
    const planner::PlanResult r = motion_planner.plan(q[2 * k], q[2 * k + 1], opt);
    if (r.status == planner::PlanStatus::kInvalidRequest) {
      std::cerr << "graspsim plan: error: " << r.message << "\n";
      return kExitBadInput;
    }
    ms.push_back(r.planning_time_s * 1000);
    ++statuses[planner::planStatusName(r.status)];
    solved += r.ok();
  }
  std::vector<ArmVector> goals;
  for (int k = 0; k < args.queries; ++k) goals.push_back(q[2 * k + 1]);
  const sim::World home_world(scene);
  const CheckTiming checks = timeCollisionChecks(checker, rng);
  nlohmann::json j = {{"scenario", args.scenario},
                      {"seed", seed},
                      {"planner", args.planner},
                      {"time_budget_s", args.time_budget_s},
                      {"queries", args.queries},
                      {"solved", solved},
                      {"statuses", statuses},
                      {"median_ms", percentile(ms, 0.5)},
                      {"p95_ms", percentile(ms, 0.95)},
                      {"max_ms", percentile(ms, 1.0)},
                      {"collision_check_us", checks.mean_us},
                      {"random_configurations_valid", checks.valid_fraction},
                      {"ik", ikStatistics(scene, goals, home_world.armQ(), seed)}};
  const std::filesystem::path dir(args.out);
  try {
    std::filesystem::create_directories(dir);
    api::writeJson(j, dir / "plan.json");
  } catch (const std::exception& e) {  // an unwritable --out, a full disk
    std::cerr << "graspsim plan: error: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::cout << fmt::format("{} seed {}: {} solved {}/{}, median {:.1f} ms, p95 {:.1f} ms, check {:.1f} us -> {}\n",
                           scenario.name, seed, args.planner, solved, args.queries, j["median_ms"].get<double>(),
                           j["p95_ms"].get<double>(), j["collision_check_us"].get<double>(),
                           (dir / "plan.json").string());
  return solved == args.queries ? 0 : 1;
}

CLI::App* addPlanCommand(CLI::App& app, PlanArgs& args) {
  CLI::App* cmd =
      app.add_subcommand("plan",
                         "Plan random collision-free start/goal queries in a scenario's scene (OMPL over\n"
                         "MuJoCo collision checking; the scenario's objects are known obstacles) and report\n"
                         "planning times, collision-check cost and IK statistics in DIR/plan.json.\n"
                         "Exit code: 0 all queries solved, 1 some failed, 2 bad input or usage.");
  cmd->add_option("scenario", args.scenario, "Scenario YAML file")->required();
  cmd->add_option("--queries", args.queries, "Number of start/goal queries")->capture_default_str();
  cmd->add_option("--seed", args.seed,
                  "Seed of the scene sample, the queries and the planner "
                  "(default: the scenario's 'seed')");
  cmd->add_option("--planner", args.planner, "RRTConnect, RRTstar, PRM, BiTRRT or KPIECE1")->capture_default_str();
  cmd->add_option("--budget", args.time_budget_s, "Time budget per query, s")->capture_default_str();
  cmd->add_option("--out", args.out, "Output directory (created if missing)")->capture_default_str();
  return cmd;
}

}  // namespace graspsim::cli
