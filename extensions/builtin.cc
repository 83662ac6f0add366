#include "extensions/builtin.h"

#include <random>

#include "perception/pipeline.h"
#include "perception/public_types.h"

namespace graspsim::extensions {

namespace {

class RansacDetector : public Detector {
 public:
  Detections detect(const DetectionRequest& r) override {
    const perception::PipelineOptions options = perception::worldFrameOptions(r.table, r.cameras.front().X_WC);
    std::mt19937_64 rng(r.seed);
    return perception::toPublic(perception::detectObjects(r.cloud, r.normals, options, rng));
  }
};

class BuiltinGraspGenerator : public GraspGenerator {
 public:
  std::vector<GraspCandidate> generate(const GraspRequest& r) override {
    const perception::PipelineOptions options = perception::worldFrameOptions(r.table, r.cameras.front().X_WC);
    perception::GraspPlan plan;
    perception::addGrasps(r.cloud, perception::fromPublic(r.target), r.target_index,
                          r.detections.clusters.at(static_cast<std::size_t>(r.target.cluster)), options.viewpoint,
                          options.grasps, plan);
    perception::sortCandidates(plan);
    for (std::string& why : plan.rejections) note(std::move(why));
    std::vector<GraspCandidate> out;
    out.reserve(plan.candidates.size());
    for (const perception::GraspCandidate& g : plan.candidates) out.push_back(perception::toPublic(g));
    return out;
  }
};

}  // namespace

std::unique_ptr<Detector> makeRansacDetector() { return std::make_unique<RansacDetector>(); }
std::unique_ptr<GraspGenerator> makeBuiltinGraspGenerator() { return std::make_unique<BuiltinGraspGenerator>(); }

}  // namespace graspsim::extensions
