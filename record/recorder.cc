#include "record/recorder.h"

#include <ctime>
#include <filesystem>

#include "common/sha256.h"

namespace graspsim::record {

namespace {

std::string nameOr(const mjModel* m, mjtObj type, int id, const std::string& fallback) {
  const char* n = mj_id2name(m, type, id);
  return n != nullptr && *n != '\0' ? n : fallback;
}

// "joint" for a hinge or slide, "joint[x]" .. for the coordinates of a free or ball joint.
void jointLabels(const mjModel* m, bool velocities, nlohmann::json& out) {
  static const char* kFreePos[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
  static const char* kFreeVel[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  static const char* kBallPos[] = {"qw", "qx", "qy", "qz"};
  static const char* kBallVel[] = {"wx", "wy", "wz"};
  for (int j = 0; j < m->njnt; ++j) {
    const std::string name = nameOr(m, mjOBJ_JOINT, j, "joint" + std::to_string(j));
    const char* const* parts = nullptr;
    int n = 1;
    if (m->jnt_type[j] == mjJNT_FREE) {
      parts = velocities ? kFreeVel : kFreePos;
      n = velocities ? 6 : 7;
    } else if (m->jnt_type[j] == mjJNT_BALL) {
      parts = velocities ? kBallVel : kBallPos;
      n = velocities ? 3 : 4;
    }
    for (int k = 0; k < n; ++k) out.push_back(parts ? name + "[" + parts[k] + "]" : name);
  }
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string modelSha256(const mjModel* m) {
  std::string bytes(static_cast<std::size_t>(mj_sizeModel(m)), '\0');
  mj_saveModel(m, nullptr, bytes.data(), static_cast<int>(bytes.size()));
  return common::sha256Of(bytes);
}

nlohmann::json recordingHeader(const scenario::Scenario& scenario, uint64_t seed, runner::WorldSource world_source,
                               const sim::World& world, int stride) {
  const mjModel* m = world.model();
  const sim::SceneIds& ids = world.scene().ids();
  nlohmann::json qpos_names = nlohmann::json::array(), qvel_names = nlohmann::json::array(),
                 ctrl_names = nlohmann::json::array(), arm = nlohmann::json::array(),
                 cameras = nlohmann::json::array(), objects = nlohmann::json::array();
  jointLabels(m, false, qpos_names);
  jointLabels(m, true, qvel_names);
  for (int a = 0; a < m->nu; ++a) ctrl_names.push_back(nameOr(m, mjOBJ_ACTUATOR, a, "actuator" + std::to_string(a)));
  for (int adr : ids.arm_qpos) arm.push_back(adr);
  for (const scenario::CameraInstance& c : world.scene().instance().cameras) cameras.push_back(c.name);
  for (const scenario::ObjectInstance& o : world.scene().instance().objects) objects.push_back(o.name);
  return {{"format", "graspsim recording"},
          {"format_version", kFormatVersion},
          {"graspsim_version", GRASPSIM_VERSION},
          {"mujoco_version", mj_versionString()},
          {"created", utcNow()},
          {"scenario", std::filesystem::absolute(scenario.file).lexically_normal().string()},
          {"scenario_name", scenario.name},
          {"scenario_sha256", common::sha256OfFile(scenario.file)},
          {"model_sha256", modelSha256(m)},
          {"seed", seed},
          {"world_model", world_source == runner::WorldSource::kGroundTruth ? "ground_truth" : "perception"},
          {"timestep", m->opt.timestep},
          {"stride", stride},
          {"nq", m->nq},
          {"nv", m->nv},
          {"nu", m->nu},
          {"qpos_names", qpos_names},
          {"qvel_names", qvel_names},
          {"ctrl_names", ctrl_names},
          {"arm_qpos", arm},
          {"finger_qpos", {ids.finger_left_qpos, ids.finger_right_qpos}},
          {"target", world.scene().instance().targetIndex()},
          {"objects", objects},
          {"cameras", cameras}};
}

void stepState(const sim::World& world, long step, StepState& s) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  s.step = step;
  s.time = d->time;
  s.qpos.assign(d->qpos, d->qpos + m->nq);
  s.qvel.assign(d->qvel, d->qvel + m->nv);
  s.ctrl.assign(d->ctrl, d->ctrl + m->nu);
  s.pads = {};
  const int pads[2] = {world.scene().ids().pad_left_geom, world.scene().ids().pad_right_geom};
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    for (int p = 0; p < 2; ++p) {
      if (con.geom1 != pads[p] && con.geom2 != pads[p]) continue;
      PadState& pad = s.pads[static_cast<std::size_t>(p)];
      if (pad.contacts == 0) pad.geom = con.geom1 == pads[p] ? con.geom2 : con.geom1;
      ++pad.contacts;
      mjtNum force[6];
      mj_contactForce(m, d, c, force);
      pad.normal_force += force[0];
    }
  }
}

template <class Write>
void FileSink::guarded(Write write) {
  if (!error_.empty()) return;
  try {
    write();
  } catch (const std::runtime_error& e) {
    error_ = e.what();
  }
}

void FileSink::begin(const nlohmann::json& header) {
  guarded([&] { writer_ = std::make_unique<RecordingWriter>(file_, header); });
}
void FileSink::step(const StepState& s) {
  guarded([&] { writer_->step(s); });
}
void FileSink::event(const nlohmann::json& e) {
  guarded([&] { writer_->event(e); });
}

void FileSink::close() {
  guarded([&] {
    if (writer_) writer_->close();
  });
  if (!error_.empty()) throw std::runtime_error(error_);
}

Recorder::Recorder(RecordSink& sink, const scenario::Scenario& scenario, uint64_t seed,
                   runner::WorldSource world_source, RecorderOptions options)
    : sink_(sink), scenario_(scenario), seed_(seed), world_source_(world_source), options_(options) {
  if (options_.stride < 1) throw std::invalid_argument("Recorder: the stride must be at least 1");
}

void Recorder::started(const sim::World& world) {
  world_ = &world;
  sink_.begin(recordingHeader(scenario_, seed_, world_source_, world, options_.stride));
  write(0);  // the initial state
}

void Recorder::stageBegan(const std::string& stage, double sim_time) {
  sink_.event({{"type", "stage_begin"}, {"t", sim_time}, {"stage", stage}});
}

void Recorder::stageEnded(const runner::ExecutedStage& stage) {
  if (last_step_ != last_written_) write(last_step_);  // a stage's last state is always kept
  sink_.event({{"type", "stage_end"},
                  {"t", stage.end_s},
                  {"stage", stage.name},
                  {"t0", stage.start_s},
                  {"ok", stage.ok},
                  {"comment", stage.comment}});
}

void Recorder::planned(const std::string& stage, const sim::JointTrajectory& trajectory, double sim_time) {
  nlohmann::json points = nlohmann::json::array();
  for (const sim::TrajectoryPoint& p : trajectory.points()) {
    nlohmann::json row = {p.t};
    for (int j = 0; j < p.q.size(); ++j) row.push_back(p.q[j]);
    for (int j = 0; j < p.qd.size(); ++j) row.push_back(p.qd[j]);
    points.push_back(std::move(row));
  }
  sink_.event({{"type", "trajectory"}, {"t", sim_time}, {"stage", stage}, {"points", std::move(points)}});
}

void Recorder::stepped(const sim::World&, long step) {  // the world started() saw
  last_step_ = step;
  if (step % options_.stride == 0) write(step);
}

void Recorder::write(long step) {
  stepState(*world_, step, state_);
  sink_.step(state_);
  last_written_ = step;
}

void Recorder::finished(const runner::EpisodeResult& result) {
  if (world_ == nullptr) return;
  if (last_step_ != last_written_) write(last_step_);
  sink_.event({{"type", "result"},
                  {"t", result.sim_time_s},
                  {"outcome", runner::outcomeName(result.outcome())},
                  {"success", result.success()},
                  {"failure", result.failure ? result.failure->toJson() : nlohmann::json()},
                  {"metrics", result.metrics},
                  {"attempts", result.attempts},
                  {"task", result.task}});
}

}  // namespace graspsim::record
