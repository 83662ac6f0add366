// The plugin the plugin tests load (tests/cli/plugin_cli_test.cc): grasp generators that wrap the
// built-in one, propose nothing, throw, crash or hang, and a detector that wraps the built-in one.
#include <graspsim/plugin.h>

#include <chrono>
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

}  // namespace

GRASPSIM_PLUGIN(registry) {
  registry.addGraspGenerator("test_inverted", [] { return std::make_unique<Inverted>(); });
  registry.addGraspGenerator("test_nothing", [] { return std::make_unique<Nothing>(); });
  registry.addGraspGenerator("test_throws", [] { return std::make_unique<Throws>(); });
  registry.addGraspGenerator("test_crashes", [] { return std::make_unique<Crashes>(); });
  registry.addGraspGenerator("test_hangs", [] { return std::make_unique<Hangs>(); });
  registry.addDetector("test_confident", [] { return std::make_unique<Confident>(); });
}
