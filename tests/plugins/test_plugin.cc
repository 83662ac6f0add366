// The plugin the plugin tests load (tests/cli/plugin_cli_test.cc): grasp generators that wrap the
// built-in one, propose nothing, throw, crash or hang, a detector that wraps the built-in one, and
// stage types of each role (a wrist shake, a fixed pose, a joint-space connection) and two that
// misbehave (a throw, a NaN waypoint), and episode observers: one that measures the TCP's speed,
// one that throws, one that crashes and one whose metric is NaN.
#include <graspsim/plugin.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <stdexcept>
#include <thread>

namespace {

// The built-in candidates with each score turned over (1 - score): the planner then tries the
// worst first, which a test sees in the result's grasp scores.
class Inverted : public graspsim::GraspGenerator {
 public:
  Inverted() : builtin_(graspsim::registry().makeGraspGenerator("builtin")) {}
  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest& request) override {
    std::vector<graspsim::GraspCandidate> out = builtin_->generate(request);
    for (graspsim::GraspCandidate& g : out) g.score = 1.0 - g.score;
    ++calls_;
    note("inverted " + std::to_string(out.size()) + " candidates, call " + std::to_string(calls_));
    return out;
  }

 private:
  std::unique_ptr<graspsim::GraspGenerator> builtin_;
  int calls_ = 0;  // per instance: one episode's
};

class Nothing : public graspsim::GraspGenerator {
 public:
  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest&) override {
    note("the test plugin proposes nothing");
    return {};
  }
};

class Throws : public graspsim::GraspGenerator {
 public:
  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest&) override {
    throw std::runtime_error("the model file grasps.onnx is missing");
  }
};

class Crashes : public graspsim::GraspGenerator {
 public:
  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest&) override {
    std::raise(SIGSEGV);
    return {};
  }
};

class Hangs : public graspsim::GraspGenerator {
 public:
  std::vector<graspsim::GraspCandidate> generate(const graspsim::GraspRequest&) override {
    for (;;) std::this_thread::sleep_for(std::chrono::seconds(1));
  }
};

// The built-in detector, keeping only the detections it is sure of.
class Confident : public graspsim::Detector {
 public:
  Confident() : ransac_(graspsim::registry().makeDetector("ransac")) {}
  graspsim::Detections detect(const graspsim::DetectionRequest& request) override {
    graspsim::Detections found = ransac_->detect(request);
    std::erase_if(found.objects, [](const graspsim::Detection& d) { return d.confidence < 0.3; });
    found.notes.push_back("test_confident kept " + std::to_string(found.objects.size()));
    return found;
  }

 private:
  std::unique_ptr<graspsim::Detector> ransac_;
};

// Turns the last joint by `angle` and back, `times` times: the held object must stay held.
class Shake : public graspsim::PropagatingStage {
 public:
  Shake(double angle, int times) : angle_(angle), times_(times) {}
  std::vector<graspsim::StageMotion> propagate(const graspsim::StageState& start,
                                               const graspsim::StageTools&) override {
    graspsim::StageMotion m;
    for (int i = 0; i < times_; ++i) {
      std::vector<double> turned = start.q;
      turned.back() += angle_;
      m.waypoints.push_back(turned);
      m.waypoints.push_back(start.q);
    }
    m.speed = 0.2;
    m.comment = "shake " + std::to_string(times_) + "x";
    return {m};
  }

 private:
  double angle_;
  int times_;
};

// Spawns `joints` (one per arm joint).
class Pose : public graspsim::GeneratorStage {
 public:
  explicit Pose(std::vector<double> q) : q_(std::move(q)) {}
  std::vector<graspsim::SpawnedState> spawn(const graspsim::StageTools&) override {
    return {{.q = q_, .cost = 0.0, .comment = "the test pose"}};
  }

 private:
  std::vector<double> q_;
};

// The straight line in joint space when it is free, else the tools' planner.
class Line : public graspsim::ConnectingStage {
 public:
  graspsim::StageMotion connect(const graspsim::StageState& from, const graspsim::StageState& to,
                                const graspsim::StageTools& tools) override {
    graspsim::StageMotion m;
    m.waypoints = {to.q};
    std::vector<double> mid = from.q;
    for (std::size_t i = 0; i < mid.size(); ++i) mid[i] = 0.5 * (from.q[i] + to.q[i]);
    if (tools.collisionFree(mid)) return m;
    m.waypoints = tools.planPath(from.q, to.q, 2.0);
    if (m.waypoints.empty()) return graspsim::StageMotion::failure("no path");
    m.waypoints.erase(m.waypoints.begin());  // the start
    return m;
  }
};

class StageThrows : public graspsim::PropagatingStage {
 public:
  std::vector<graspsim::StageMotion> propagate(const graspsim::StageState&, const graspsim::StageTools&) override {
    throw std::runtime_error("the stage's model is missing");
  }
};

class StageNaN : public graspsim::PropagatingStage {
 public:
  std::vector<graspsim::StageMotion> propagate(const graspsim::StageState& start,
                                               const graspsim::StageTools&) override {
    graspsim::StageMotion m;
    m.waypoints = {start.q};
    m.waypoints[0][0] = std::nan("");
    return {m};
  }
};

// The TCP's largest speed between two looks (every 10 ms), what it saw, and the outcome.
class TcpSpeed : public graspsim::Observer {
 public:
  void started(const graspsim::WorldView& w) override { last_ = w; }
  void stageEnded(const graspsim::ExecutedStageView&) override { ++stages_; }
  void stepped(const graspsim::WorldView& w) override {
    max_ = std::max(max_, (w.tcp.translation() - last_.tcp.translation()).norm() / (w.time - last_.time));
    last_ = w;
    ++steps_;
  }
  void finished(const std::string& outcome, const graspsim::WorldView& w) override {
    success_ = outcome == "success";
    target_z_ = w.objects.at(static_cast<std::size_t>(w.target)).pose.translation().z();
  }
  std::map<std::string, double> metrics() const override {
    return {{"max_tcp_speed_mps", max_}, {"looks", steps_}, {"stages", stages_}, {"success", success_ ? 1 : 0},
            {"target_z_m", target_z_}};
  }

 private:
  graspsim::WorldView last_;
  double max_ = 0, steps_ = 0, stages_ = 0, target_z_ = 0;
  bool success_ = false;
};

class ObserverThrows : public graspsim::Observer {
 public:
  void stepped(const graspsim::WorldView& w) override {
    if (w.time > 1.0) throw std::runtime_error("the metrics database is down");
  }
  std::map<std::string, double> metrics() const override { return {}; }
};

// Crashes in a control step, where the crash handlers are installed once for the stage.
class ObserverCrashes : public graspsim::Observer {
 public:
  void stepped(const graspsim::WorldView& w) override {
    if (w.time > 1.0) std::raise(SIGSEGV);
  }
  std::map<std::string, double> metrics() const override { return {}; }
};

class ObserverNaN : public graspsim::Observer {
 public:
  std::map<std::string, double> metrics() const override { return {{"bad", std::nan("")}}; }
};

}  // namespace

GRASPSIM_PLUGIN(registry) {
  registry.addObserver("test_tcp_speed", [] { return std::make_unique<TcpSpeed>(); });
  registry.addObserver("test_observer_throws", [] { return std::make_unique<ObserverThrows>(); });
  registry.addObserver("test_observer_nan", [] { return std::make_unique<ObserverNaN>(); });
  registry.addObserver("test_observer_crashes", [] { return std::make_unique<ObserverCrashes>(); });
  using Rule = graspsim::StagePropertyRule;
  registry.addStage("test_shake",
                    {.role = graspsim::StageRole::kPropagating,
                     .properties = {{.key = "angle", .min = 0.0, .max = 1.5, .required = true},
                                    {.key = "times", .kind = Rule::Kind::kInteger, .min = 1, .max = 5}}},
                    [](const graspsim::StageProperties& p) {
                      return std::make_unique<Shake>(p.number("angle", 0.0), static_cast<int>(p.number("times", 1)));
                    });
  registry.addStage("test_pose",
                    {.role = graspsim::StageRole::kGenerator,
                     .properties = {{.key = "joints", .kind = Rule::Kind::kNumbers, .required = true}}},
                    [](const graspsim::StageProperties& p) { return std::make_unique<Pose>(p.numbers("joints")); });
  registry.addStage("test_line", {.role = graspsim::StageRole::kConnecting},
                    [](const graspsim::StageProperties&) { return std::make_unique<Line>(); });
  registry.addStage("test_stage_throws", {}, [](const graspsim::StageProperties&) { return std::make_unique<StageThrows>(); });
  registry.addStage("test_stage_nan", {}, [](const graspsim::StageProperties&) { return std::make_unique<StageNaN>(); });
  registry.addGraspGenerator("test_inverted", [] { return std::make_unique<Inverted>(); });
  registry.addGraspGenerator("test_nothing", [] { return std::make_unique<Nothing>(); });
  registry.addGraspGenerator("test_throws", [] { return std::make_unique<Throws>(); });
  registry.addGraspGenerator("test_crashes", [] { return std::make_unique<Crashes>(); });
  registry.addGraspGenerator("test_hangs", [] { return std::make_unique<Hangs>(); });
  registry.addDetector("test_confident", [] { return std::make_unique<Confident>(); });
}
