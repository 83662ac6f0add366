#include "runner/extensions.h"

#include <fmt/format.h>
#include <graspsim/registry.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "common/yaml_diagnostics.h"
#include "extensions/grasp_process.h"
#include "extensions/registry_impl.h"

namespace graspsim::runner {

ExtensionIdentity ExtensionIdentity::registered(ExtensionKind kind, const std::string& name) {
  ExtensionIdentity id;
  id.origin = registry().origin(kind, name);
  if (id.origin == extensions::kBuiltInOrigin) id.origin.clear();
  id.crash_name = fmt::format("{} '{}'", extensionKindName(kind), name);
  id.text = "the " + id.crash_name + (id.origin.empty() ? "" : " (of " + id.origin + ")");
  return id;
}

ExtensionIdentity ExtensionIdentity::process(const std::string& command) {
  ExtensionIdentity id;
  id.text = "the grasp process '" + command + "'";
  id.failed = ": ";
  return id;
}

namespace {

// "file:line:column: error: 'perception.KEY': ", or the scenario's file for a default.
std::string errorAt(const common::SourceLoc& at, const std::string& file, const std::string& key) {
  return (at.file.empty() ? file : at.str()) + ": error: '" + key + "': ";
}

// The error of a name nothing registered, at its line; empty when it is registered.
std::string unregistered(ExtensionKind kind, const std::string& name, const common::SourceLoc& at,
                         const std::string& file, const std::string& key) {
  if (registry().has(kind, name)) return "";
  return errorAt(at, file, key) + fmt::format("no {} is registered as '{}' (registered: {}); a plugin's are "
                                              "registered by loading it with --plugin FILE.so",
                                              extensionKindName(kind), name,
                                              registry().names(kind).empty() ? "none"
                                                                             : common::yaml::join(registry().names(kind), ", "));
}

bool rotation(const Eigen::Matrix3d& R) {
  constexpr double kTolerance = 1e-4;
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= kTolerance &&
         R.determinant() > 0;
}

std::string badIndices(const std::vector<int>& indices, std::size_t size) {
  for (int i : indices) {
    if (i < 0 || static_cast<std::size_t>(i) >= size) return fmt::format("point {} is not in the cloud of {}", i, size);
  }
  return "";
}

}  // namespace

std::string invalidDetections(const Detections& found, std::size_t cloud_size) {
  for (std::size_t k = 0; k < found.clusters.size(); ++k) {
    if (std::string why = badIndices(found.clusters[k], cloud_size); !why.empty())
      return fmt::format("cluster {}: {}", k, why);
  }
  for (std::size_t d = 0; d < found.objects.size(); ++d) {
    const Detection& o = found.objects[d];
    const auto bad = [&](const std::string& why) { return fmt::format("object {}: {}", d, why); };
    if (o.cluster < 0 || static_cast<std::size_t>(o.cluster) >= found.clusters.size()) {
      return bad(fmt::format("'cluster' is {}, but there are {} clusters", o.cluster, found.clusters.size()));
    }
    if (found.clusters[static_cast<std::size_t>(o.cluster)].empty()) return bad("its cluster has no points");
    if (!o.center.allFinite() || !o.size.allFinite() || !o.axes.allFinite()) return bad("a centre, size or axis is not finite");
    if (!rotation(o.axes)) return bad("'axes' is not a rotation (orthonormal columns, right-handed)");
    if ((o.size.array() <= 0).any()) return bad("a size is not positive");
    if (o.shape == Shape::kCylinder && std::abs(o.size.x() - o.size.y()) > 1e-9) {
      return bad("a cylinder's size must be its diameter twice, then its height");
    }
    if (!(o.confidence >= 0 && o.confidence <= 1)) return bad(fmt::format("'confidence' {} is not in [0, 1]", o.confidence));
    if (!(o.explained >= 0 && o.explained <= 1)) return bad(fmt::format("'explained' {} is not in [0, 1]", o.explained));
    if (std::string why = badIndices(o.inliers, cloud_size); !why.empty()) return bad("inliers: " + why);
  }
  return "";
}

std::string invalidCandidate(const GraspCandidate& g, std::size_t index) {
  const auto bad = [&](const std::string& why) { return fmt::format("candidate {}: {}", index, why); };
  if (!g.pose.matrix().allFinite()) return bad("its pose is not finite");
  if (!rotation(g.pose.linear())) return bad("its pose's rotation is not a rotation");
  if (!(std::isfinite(g.width) && g.width >= 0)) return bad(fmt::format("'width' {} is not a width", g.width));
  if (!(g.score >= 0 && g.score <= 1)) return bad(fmt::format("'score' {} is not in [0, 1]", g.score));
  return "";
}

std::vector<std::string> extensionNameErrors(const scenario::Scenario& sc) {
  std::vector<std::string> errors;
  const bool process = sc.perception.grasp_process.has_value();
  for (std::string e : {unregistered(ExtensionKind::kDetector, sc.perception.detector, sc.perception.detector_loc,
                                     sc.file, "perception.detector"),
                        process ? "" : unregistered(ExtensionKind::kGraspGenerator, sc.perception.grasp_generator,
                                                    sc.perception.grasp_generator_loc, sc.file,
                                                    "perception.grasp_generator")}) {
    if (!e.empty()) errors.push_back(std::move(e));
  }
  for (std::size_t i = 0; i < sc.observers.size(); ++i) {
    const scenario::ObserverSpec& o = sc.observers[i];
    std::string e = unregistered(ExtensionKind::kObserver, o.name, o.loc, sc.file, fmt::format("observers[{}]", i));
    if (!e.empty()) errors.push_back(std::move(e));
  }
  return errors;
}

EpisodeExtensions::EpisodeExtensions(const scenario::Scenario& sc)
    : detector_name_(sc.perception.detector),
      generator_name_(sc.perception.grasp_process ? extensions::processName(sc.perception.grasp_process->command)
                                                  : sc.perception.grasp_generator),
      process_(sc.perception.grasp_process) {
  if (const std::vector<std::string> errors = extensionNameErrors(sc); !errors.empty()) {
    throw std::invalid_argument(errors.front());
  }
  detector_who_ = ExtensionIdentity::registered(ExtensionKind::kDetector, detector_name_);
  generator_who_ = process_ ? ExtensionIdentity::process(generator_name_)
                            : ExtensionIdentity::registered(ExtensionKind::kGraspGenerator, generator_name_);
}

Detections EpisodeExtensions::detect(const DetectionRequest& request) {
  constexpr FailureReason kReason = FailureReason::kDetectorError;
  // Made at its first call: a factory that throws or makes nothing fails the episode there.
  Detections found = guarded(detector_who_, kReason, [&] {
    if (!detector_) detector_ = registry().makeDetector(detector_name_);
    return detector_->detect(request);
  });
  if (std::string why = invalidDetections(found, request.cloud.size()); !why.empty()) {
    throw PluginFailure(kReason, detector_who_.text + " answered " + why);
  }
  return found;
}

std::vector<planner::stages::GraspOption> EpisodeExtensions::grasps(const GraspRequest& request,
                                                                    std::vector<std::string>& notes) {
  constexpr FailureReason kReason = FailureReason::kGraspGeneratorError;
  std::vector<GraspCandidate> proposed = guarded(generator_who_, kReason, [&] {
    if (!generator_) {
      generator_ = process_ ? extensions::makeProcessGraspGenerator(process_->command, process_->timeout_s)
                            : registry().makeGraspGenerator(generator_name_);
    }
    generator_->clearNotes();
    return generator_->generate(request);
  });
  notes = generator_->notes();
  for (std::size_t i = 0; i < proposed.size(); ++i) {
    if (std::string why = invalidCandidate(proposed[i], i); !why.empty()) {
      throw PluginFailure(kReason, generator_who_.text + " answered " + why);
    }
  }
  std::stable_sort(proposed.begin(), proposed.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) { return a.score > b.score; });
  std::vector<planner::stages::GraspOption> out;
  for (std::size_t i = 0; i < proposed.size() && i < kMaxGrasps; ++i) {
    out.push_back({proposed[i].pose, proposed[i].score, proposed[i].width});
  }
  return out;
}

}  // namespace graspsim::runner
