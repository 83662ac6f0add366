#include "record/replay.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "record/recorder.h"
#include "sim/trajectory.h"

namespace graspsim::record {

namespace {

namespace fs = std::filesystem;

const cv::Scalar kWhite(255, 255, 255), kGreen(80, 200, 80), kRed(60, 60, 230), kGrey(150, 150, 150);

void writePicture(const cv::Mat& image, const std::string& file) {
  bool ok = false;
  try {
    ok = cv::imwrite(file, image);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(file + ": error: cannot write the image: " + e.what());
  }
  if (!ok) throw std::runtime_error(file + ": error: cannot write the image (is the extension .png or .jpg?)");
}

// Text on a dark band, so that it reads on any background.
void label(cv::Mat& img, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour) {
  int base = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &base);
  cv::Rect band(at.x - 3, at.y - size.height - 4, size.width + 6, size.height + base + 6);
  band &= cv::Rect(0, 0, img.cols, img.rows);
  if (band.area() > 0) {
    cv::Mat roi = img(band);
    roi *= 0.35;
  }
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

const nlohmann::json* resultEvent(const Recording& rec) {
  for (auto it = rec.events.rbegin(); it != rec.events.rend(); ++it) {
    if (it->value("type", "") == "result") return &*it;
  }
  return nullptr;
}

}  // namespace

std::vector<StageSpan> stageSpans(const Recording& rec) {
  std::vector<StageSpan> spans;
  for (const nlohmann::json& e : rec.events) {
    const std::string type = e.value("type", "");
    if (type == "stage_begin") {
      spans.push_back({e.value("stage", ""), e.value("t", 0.0), e.value("t", 0.0), true, ""});
    } else if (type == "stage_end" && !spans.empty()) {
      spans.back().t1 = e.value("t", spans.back().t0);
      spans.back().ok = e.value("ok", true);
      spans.back().comment = e.value("comment", "");
    }
  }
  return spans;
}

Replay::Replay(const Recording& rec, const scenario::Scenario& scenario, ReplayOptions options)
    : rec_(rec), options_(std::move(options)) {
  if (rec_.steps.empty()) throw std::invalid_argument("the recording holds no state");
  const uint64_t seed = rec_.header.at("seed").get<uint64_t>();
  const scenario::SceneInstance instance = scenario::sample(scenario, seed);
  scene_ = sim::Scene::compile(instance);
  const mjModel* m = scene_->model();
  for (const StepState& s : rec_.steps) {
    if (s.qpos.size() != static_cast<std::size_t>(m->nq) || s.qvel.size() != static_cast<std::size_t>(m->nv)) {
      throw std::invalid_argument(fmt::format("the recording's states have {} qpos and {} qvel values, this scene's "
                                              "model {} and {}",
                                              s.qpos.size(), s.qvel.size(), m->nq, m->nv));
    }
  }
  if (options_.camera == "overview") {
    // From the front left, above the table: the robot, the table and what is on it.
    view_.camera = -1;
    const scenario::SceneInstance& inst = scene_->instance();
    Eigen::Vector3d centre(scenario.table.center_xy[0], scenario.table.center_xy[1], scenario.table.height);
    if (!inst.objects.empty()) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const scenario::ObjectInstance& o : inst.objects) sum += o.X_WO.translation();
      centre = 0.5 * (centre + sum / static_cast<double>(inst.objects.size()));
    }
    view_.lookat = centre + Eigen::Vector3d(0, 0, 0.15);
    view_.distance = 1.8;
    view_.azimuth = 150;
    view_.elevation = -25;
  } else {
    const auto& cams = scene_->instance().cameras;
    std::string names;
    for (std::size_t i = 0; i < cams.size(); ++i) {
      if (cams[i].name == options_.camera) view_.camera = static_cast<int>(i);
      names += (i ? ", " : "") + cams[i].name;
    }
    if (view_.camera < 0) {
      throw std::invalid_argument("--camera: the scene has no camera '" + options_.camera + "' (it has: overview" +
                                  (names.empty() ? "" : ", " + names) + ")");
    }
  }
  world_ = std::make_unique<sim::World>(scene_);
  view_.shadows = options_.shadow_size > 0;
  renderer_ = std::make_unique<sim::Renderer>(scene_, options_.width, options_.height, options_.shadow_size);
  spans_ = stageSpans(rec_);
  if (const nlohmann::json* r = resultEvent(rec_)) {
    outcome_ = r->value("outcome", "");
    if (r->contains("failure") && r->at("failure").is_object()) outcome_message_ = r->at("failure").value("message", "");
  } else {
    outcome_ = "incomplete";
    outcome_message_ = "the recording ends without a result (its process died)";
  }
}

Replay::~Replay() = default;

std::string Replay::modelSha256() const { return record::modelSha256(scene_->model()); }

std::size_t Replay::indexAt(double t) const {
  const auto it = std::upper_bound(rec_.steps.begin(), rec_.steps.end(), t,
                                   [](double time, const StepState& s) { return time < s.time; });
  return it == rec_.steps.begin() ? 0 : static_cast<std::size_t>(it - rec_.steps.begin()) - 1;
}

std::size_t Replay::frameCount() const {
  const double span = rec_.steps.back().time - rec_.steps.front().time;
  return static_cast<std::size_t>(std::floor(span * options_.fps)) + 1 + static_cast<std::size_t>(options_.fps);
}

cv::Mat Replay::frame(std::size_t i) {
  const std::size_t moving = frameCount() - static_cast<std::size_t>(options_.fps);
  if (i >= moving) return render(rec_.steps.size() - 1, true);
  return render(indexAt(rec_.steps.front().time + static_cast<double>(i) / options_.fps), false);
}

cv::Mat Replay::render(std::size_t index, bool final) {
  const StepState& s = rec_.steps.at(index);
  const mjModel* m = scene_->model();
  mjData* d = world_->data();
  std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), d->qvel);
  d->time = s.time;
  mj_kinematics(m, d);
  mj_camlight(m, d);
  renderer_->renderColour(*world_, view_, options_.width, options_.height, rgb_);
  cv::Mat rgb(options_.height, options_.width, CV_8UC3, rgb_.data());
  cv::Mat img;
  cv::cvtColor(rgb, img, cv::COLOR_RGB2BGR);

  std::string stage = "look and plan";
  for (const StageSpan& span : spans_) {
    if (span.t0 <= s.time && s.time <= span.t1) stage = span.name;
  }
  const double scale = options_.height / 480.0 * 0.55;
  const int line = static_cast<int>(24 * options_.height / 480.0);
  label(img, fmt::format("{} seed {}", rec_.header.value("scenario_name", ""), rec_.header.value("seed", 0)),
        {8, line}, scale, kWhite);
  label(img, "stage: " + stage, {8, 2 * line}, scale, kWhite);
  label(img,
        fmt::format("t = {:.3f} s   grip {:.1f} mm   pads {:.1f} N / {:.1f} N", s.time, world_->gripperWidth() * 1000,
                    s.pads[0].normal_force, s.pads[1].normal_force),
        {8, 3 * line}, scale, kWhite);
  if (final) {
    const bool success = outcome_ == "success";
    label(img, "outcome: " + outcome_, {8, options_.height - 2 * line}, scale * 1.4, success ? kGreen : kRed);
    if (!outcome_message_.empty()) {
      label(img, outcome_message_.substr(0, 90), {8, options_.height - line / 2}, scale * 0.8, kWhite);
    }
  }
  return img;
}

std::size_t Replay::writeVideo(const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  int fourcc = 0;
  if (ext == ".mp4") {
    fourcc = cv::VideoWriter::fourcc('a', 'v', 'c', '1');  // H.264, what browsers play in MP4
  } else if (ext == ".webm") {
    fourcc = cv::VideoWriter::fourcc('V', 'P', '9', '0');
  } else {
    throw std::runtime_error(file + ": error: a video is .mp4 (H.264) or .webm (VP9), not '" + ext + "'");
  }
  cv::VideoWriter writer;
  try {
    writer.open(file, cv::CAP_FFMPEG, fourcc, options_.fps, cv::Size(options_.width, options_.height));
  } catch (const cv::Exception& e) {
    throw std::runtime_error(file + ": error: cannot encode the video: " + e.what());
  }
  if (!writer.isOpened()) {
    throw std::runtime_error(file + ": error: OpenCV's FFmpeg backend cannot encode " +
                             (ext == ".mp4" ? std::string("H.264") : std::string("VP9")) + " here");
  }
  const std::size_t n = frameCount();
  for (std::size_t i = 0; i < n; ++i) writer.write(frame(i));
  writer.release();
  if (!fs::exists(file) || fs::file_size(file) == 0) throw std::runtime_error(file + ": error: no video was written");
  return n;
}

void Replay::writeKeyframes(const std::string& file) {
  constexpr int kMaxFrames = 24, kColumns = 4;
  struct Key {
    std::size_t index;
    std::string caption;
    bool end;
  };
  std::vector<Key> keys;
  for (const StageSpan& span : spans_) {
    if (keys.size() + 1 >= kMaxFrames) break;
    keys.push_back({indexAt(span.t0), fmt::format("{} (t = {:.2f} s)", span.name, span.t0), false});
  }
  keys.push_back({rec_.steps.size() - 1, fmt::format("end: {} (t = {:.2f} s)", outcome_, rec_.steps.back().time),
                  true});
  const int tile_w = 320, tile_h = tile_w * options_.height / options_.width, caption_h = 22;
  const int rows = (static_cast<int>(keys.size()) + kColumns - 1) / kColumns;
  cv::Mat sheet(rows * (tile_h + caption_h), kColumns * tile_w, CV_8UC3, cv::Scalar(30, 30, 30));
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const int r = static_cast<int>(k) / kColumns, c = static_cast<int>(k) % kColumns;
    cv::Mat tile;
    cv::resize(render(keys[k].index, keys[k].end), tile, cv::Size(tile_w, tile_h), 0, 0, cv::INTER_AREA);
    const cv::Rect where(c * tile_w, r * (tile_h + caption_h), tile_w, tile_h);
    tile.copyTo(sheet(where));
    const cv::Scalar colour = keys[k].end ? (outcome_ == "success" ? kGreen : kRed) : kWhite;
    if (keys[k].end) cv::rectangle(sheet, where, colour, 3);
    cv::putText(sheet, keys[k].caption.substr(0, 44), {where.x + 4, where.y + tile_h + 16}, cv::FONT_HERSHEY_SIMPLEX,
                0.42, colour, 1, cv::LINE_AA);
  }
  writePicture(sheet, file);
}

namespace {

// A planned arm trajectory of the recording, in sim time from t0, and its largest tracking error
// (the executed joint angles against the planned ones while it ran).
struct PlannedSegment {
  std::string stage;
  double t0;
  sim::JointTrajectory traj;
  double max_error = 0.0;
};

// The recording's planned trajectories ("trajectory" events) for the arm joints at qpos
// addresses `arm`, with their tracking errors. Throws std::invalid_argument for a point that does
// not hold a time and one angle and velocity per joint.
std::vector<PlannedSegment> plannedSegments(const Recording& rec, const nlohmann::json& arm) {
  const int joints = static_cast<int>(arm.size());
  std::vector<PlannedSegment> plans;
  for (const nlohmann::json& e : rec.events) {
    if (e.value("type", "") != "trajectory") continue;
    std::vector<sim::TrajectoryPoint> points;
    for (const nlohmann::json& row : e.at("points")) {
      if (row.size() != static_cast<std::size_t>(1 + 2 * joints)) {
        throw std::invalid_argument("a planned trajectory's point holds " + std::to_string(row.size()) +
                                    " values, not the time and " + std::to_string(joints) +
                                    " joint angles and velocities");
      }
      sim::TrajectoryPoint p{row.at(0).get<double>(), sim::ArmVector(joints), sim::ArmVector(joints)};
      for (int j = 0; j < joints; ++j) {
        p.q[j] = row.at(static_cast<std::size_t>(1 + j)).get<double>();
        p.qd[j] = row.at(static_cast<std::size_t>(1 + joints + j)).get<double>();
      }
      points.push_back(p);
    }
    if (points.size() >= 2) plans.push_back({e.value("stage", ""), e.value("t", 0.0), sim::JointTrajectory(points)});
  }
  for (PlannedSegment& p : plans) {
    for (const StepState& s : rec.steps) {
      if (s.time < p.t0 || s.time > p.t0 + p.traj.duration()) continue;
      const sim::ArmVector planned = p.traj.sample(s.time - p.t0).q;
      for (int j = 0; j < joints; ++j) {
        p.max_error = std::max(p.max_error, std::abs(s.qpos[arm[static_cast<std::size_t>(j)].get<std::size_t>()] - planned[j]));
      }
    }
  }
  return plans;
}

}  // namespace

void writeMotionPlot(const Recording& rec, const std::string& file) {
  if (rec.steps.empty()) throw std::invalid_argument("the recording holds no state");
  const nlohmann::json& arm = rec.header.at("arm_qpos");
  const std::size_t nq = rec.steps.front().qpos.size();
  for (const nlohmann::json& adr : arm) {
    if (!adr.is_number_unsigned() || adr.get<std::size_t>() >= nq) {
      throw std::invalid_argument("the header's arm_qpos holds " + adr.dump() + ", not a qpos index below " +
                                  std::to_string(nq));
    }
  }
  const int joints = static_cast<int>(arm.size());
  if (joints < scenario::kMinArmDof || joints > scenario::kMaxArmDof) {
    throw std::invalid_argument("the header's arm_qpos names " + std::to_string(arm.size()) + " joints, not " +
                                std::to_string(scenario::kMinArmDof) + " to " + std::to_string(scenario::kMaxArmDof));
  }
  std::vector<std::string> names;
  for (int j = 0; j < joints; ++j) {
    const int adr = arm[static_cast<std::size_t>(j)].get<int>();
    names.push_back(rec.header.at("qpos_names").at(static_cast<std::size_t>(adr)).get<std::string>());
  }
  const std::vector<PlannedSegment> plans = plannedSegments(rec, arm);

  const int W = 1200, panel_h = 150, left = 90, right = 20, top = 40;
  const int legend_h = 24 + 18 * static_cast<int>(std::min<std::size_t>(plans.size(), 12));
  const int H = top + joints * panel_h + 30 + legend_h;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const double t0 = rec.steps.front().time, t1 = std::max(rec.steps.back().time, t0 + 1e-3);
  const auto x = [&](double t) { return left + static_cast<int>((t - t0) / (t1 - t0) * (W - left - right)); };
  cv::putText(img,
              fmt::format("{} seed {}: joint angles, executed (blue) and planned (orange)",
                          rec.header.value("scenario_name", ""), rec.header.value("seed", 0)),
              {left, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  const std::vector<StageSpan> spans = stageSpans(rec);
  for (int j = 0; j < joints; ++j) {
    const std::size_t adr = arm[static_cast<std::size_t>(j)].get<std::size_t>();
    double lo = 1e9, hi = -1e9;
    for (const StepState& s : rec.steps) {
      lo = std::min(lo, s.qpos[adr]);
      hi = std::max(hi, s.qpos[adr]);
    }
    if (hi - lo < 0.05) {
      lo -= 0.025;
      hi += 0.025;
    }
    const int y0 = top + j * panel_h + 8, y1 = top + (j + 1) * panel_h - 8;
    const auto y = [&](double q) { return y1 - static_cast<int>((q - lo) / (hi - lo) * (y1 - y0)); };
    cv::rectangle(img, {left, y0}, {W - right, y1}, cv::Scalar(200, 200, 200));
    for (const StageSpan& span : spans) cv::line(img, {x(span.t0), y0}, {x(span.t0), y1}, cv::Scalar(225, 225, 225));
    cv::putText(img, names[static_cast<std::size_t>(j)].substr(0, 12), {4, (y0 + y1) / 2}, cv::FONT_HERSHEY_SIMPLEX,
                0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    cv::putText(img, fmt::format("{:.2f}", hi), {left - 44, y0 + 10}, cv::FONT_HERSHEY_SIMPLEX, 0.35, kGrey, 1);
    cv::putText(img, fmt::format("{:.2f}", lo), {left - 44, y1}, cv::FONT_HERSHEY_SIMPLEX, 0.35, kGrey, 1);
    std::vector<cv::Point> executed;
    for (const StepState& s : rec.steps) executed.emplace_back(x(s.time), y(s.qpos[adr]));
    cv::polylines(img, executed, false, cv::Scalar(200, 90, 30), 1, cv::LINE_AA);
    for (const PlannedSegment& p : plans) {
      std::vector<cv::Point> planned;
      for (double t = 0; t <= p.traj.duration(); t += 0.01) {
        planned.emplace_back(x(p.t0 + t), y(p.traj.sample(t).q[j]));
      }
      cv::polylines(img, planned, false, cv::Scalar(30, 140, 250), 1, cv::LINE_AA);
    }
  }
  const int axis_y = top + joints * panel_h + 14;
  for (double t = std::ceil(t0); t <= t1; t += 1.0) {
    cv::putText(img, fmt::format("{:.0f} s", t), {x(t) - 8, axis_y}, cv::FONT_HERSHEY_SIMPLEX, 0.4, kGrey, 1);
  }
  int ly = axis_y + 26;
  cv::putText(img, "largest tracking error per planned segment:", {left, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  for (std::size_t i = 0; i < plans.size() && i < 12; ++i) {
    ly += 18;
    cv::putText(img, fmt::format("t = {:.2f} s  {}: {:.2f} mrad", plans[i].t0, plans[i].stage, plans[i].max_error * 1000),
                {left + 10, ly}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  writePicture(img, file);
}

void writeJointCsv(const Recording& rec, const std::string& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file + ": error: cannot write");
  out << "step,t";
  for (const char* key : {"qpos_names", "qvel_names", "ctrl_names"}) {
    const std::string prefix = std::string(key).substr(0, std::string(key).find('_'));
    for (const nlohmann::json& n : rec.header.at(key)) out << "," << prefix << ":" << n.get<std::string>();
  }
  out << ",left_pad_contacts,left_pad_force_n,right_pad_contacts,right_pad_force_n,stage\n";
  const std::vector<StageSpan> spans = stageSpans(rec);
  for (const StepState& s : rec.steps) {
    out << s.step << "," << fmt::format("{:.17g}", s.time);
    for (const std::vector<double>* v : {&s.qpos, &s.qvel, &s.ctrl}) {
      for (double x : *v) out << "," << fmt::format("{:.17g}", x);
    }
    for (const PadState& p : s.pads) out << "," << p.contacts << "," << fmt::format("{:.6g}", p.normal_force);
    std::string stage;
    for (const StageSpan& span : spans) {
      if (span.t0 <= s.time && s.time <= span.t1) stage = span.name;
    }
    std::string quoted;
    for (char ch : stage) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    out << ",\"" << quoted << "\"\n";
  }
  if (!out) throw std::runtime_error(file + ": error: cannot write");
}

}  // namespace graspsim::record
