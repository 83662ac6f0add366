#include "record/recording.h"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <unistd.h>

#include <csignal>

#include <bit>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <random>

#include "record/recorder.h"
#include "record/replay.h"
#include "record/verify.h"
#include "runner/run_episode.h"
#include "scenario/scenario.h"
#include "support/files.h"

namespace graspsim::record {
namespace {

namespace fs = std::filesystem;

class RecordingTest : public graspsim::testing::TempDirTest {
 protected:
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
};

nlohmann::json smallHeader() { return {{"nq", 3}, {"nv", 2}, {"nu", 1}, {"seed", 1}}; }

// Values whose bits a lossy or careless encoding would change.
std::vector<double> awkward(std::mt19937_64& rng, std::size_t n) {
  std::vector<double> v(n);
  std::uniform_int_distribution<uint64_t> bits;
  for (double& x : v) x = std::bit_cast<double>(bits(rng));  // NaN payloads, denormals, infinities
  if (n > 0) v[0] = -0.0;
  return v;
}

std::string readBytes(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void writeBytes(const std::string& file, const std::string& bytes) {
  std::ofstream out(file, std::ios::binary);
  out << bytes;
}

TEST_F(RecordingTest, RoundTripKeepsEveryBitAndEveryEventAcrossBlocks) {
  std::mt19937_64 rng(7);
  std::vector<StepState> steps;
  {
    RecordingWriter w(path("rec"), smallHeader());
    // Enough steps for several blocks.
    for (int i = 1; i <= 30000; ++i) {
      StepState s;
      s.step = i;
      s.time = i * 1e-3;
      s.qpos = awkward(rng, 3);
      s.qvel = awkward(rng, 2);
      s.ctrl = awkward(rng, 1);
      s.pads[0] = {static_cast<uint16_t>(i % 4), i % 7 - 1, 0.25 * i};
      steps.push_back(s);
      w.step(s);
      std::string stage = std::to_string(i);
      stage.insert(0, 1, 's');  // not "s" + ...: GCC 12 warns falsely (-Wrestrict)
      if (i % 10000 == 0) w.event({{"type", "stage_end"}, {"t", s.time}, {"stage", stage}});
    }
    w.close();
  }
  const Recording r = readRecording(path("rec"));
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.header["nq"], 3);
  ASSERT_EQ(r.steps.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ASSERT_EQ(r.steps[i].step, steps[i].step);
    for (std::size_t k = 0; k < 3; ++k)
      ASSERT_EQ(std::bit_cast<uint64_t>(r.steps[i].qpos[k]), std::bit_cast<uint64_t>(steps[i].qpos[k])) << i;
    for (std::size_t k = 0; k < 2; ++k)
      ASSERT_EQ(std::bit_cast<uint64_t>(r.steps[i].qvel[k]), std::bit_cast<uint64_t>(steps[i].qvel[k])) << i;
    ASSERT_EQ(std::bit_cast<uint64_t>(r.steps[i].ctrl[0]), std::bit_cast<uint64_t>(steps[i].ctrl[0])) << i;
    ASSERT_EQ(r.steps[i].pads[0].contacts, steps[i].pads[0].contacts);
    ASSERT_EQ(r.steps[i].pads[0].geom, steps[i].pads[0].geom);
  }
  ASSERT_EQ(r.events.size(), 4u);  // three stage ends and the end
  EXPECT_EQ(r.events[1]["stage"], "s20000");
  EXPECT_EQ(r.events.back()["type"], "end");
}

TEST_F(RecordingTest, TruncatedCorruptAndFutureFilesAreErrorsNamingTheByte) {
  {
    RecordingWriter w(path("rec"), smallHeader());
    for (int i = 1; i <= 2000; ++i) w.step({i, i * 1e-3, {1, 2, 3.0 + i}, {0, i * 0.5}, {0.1}, {}});
    w.close();
  }
  const std::string good = readBytes(path("rec"));
  const auto errorOf = [&](const std::string& bytes) -> std::string {
    writeBytes(path("bad"), bytes);
    try {
      readRecording(path("bad"));
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "";
  };
  const uint32_t header_bytes = static_cast<uint32_t>(smallHeader().dump().size());
  const std::size_t block = 16 + header_bytes;  // where the first block starts
  // Cut inside the file header, the JSON header, a block's sizes and a block.
  EXPECT_NE(errorOf(good.substr(0, 5)).find("at byte 0: truncated"), std::string::npos) << errorOf(good.substr(0, 5));
  EXPECT_NE(errorOf(good.substr(0, 20)).find("at byte 16: truncated: the JSON header"), std::string::npos);
  EXPECT_NE(errorOf(good.substr(0, block + 3)).find("at byte " + std::to_string(block) + ": truncated"),
            std::string::npos);
  EXPECT_NE(errorOf(good.substr(0, good.size() - 3)).find("truncated: a block needs"), std::string::npos)
      << errorOf(good.substr(0, good.size() - 3));
  // A flipped byte in the compressed data: zstd's checksum or its decoder says so.
  std::string flipped = good;
  flipped[block + 8 + 40] ^= 0x5a;
  EXPECT_NE(errorOf(flipped).find("at byte " + std::to_string(block) + ": a corrupt block"), std::string::npos)
      << errorOf(flipped);
  // A block that declares more than a block may hold.
  std::string huge = good;
  const uint32_t big = 1u << 31;
  std::memcpy(huge.data() + block, &big, 4);
  EXPECT_NE(errorOf(huge).find("beyond what a block can hold"), std::string::npos) << errorOf(huge);
  // The format of a later graspsim.
  std::string future = good;
  future[8] = static_cast<char>(kFormatVersion + 1);
  EXPECT_NE(errorOf(future).find("at byte 8: format version 2 is newer"), std::string::npos) << errorOf(future);
  EXPECT_NE(errorOf("not a recording at all, just text").find("bad magic"), std::string::npos);
  // The header's dimensions are checked before any state is decoded.
  std::string no_dims = good;
  const std::size_t nq = no_dims.find("\"nq\"");
  no_dims[nq + 1] = 'x';
  EXPECT_NE(errorOf(no_dims).find("'nq' is missing"), std::string::npos) << errorOf(no_dims);
  // Nothing after the end record.
  EXPECT_NE(errorOf(good + good.substr(block)).find("data after the end record"), std::string::npos);
}

TEST_F(RecordingTest, AWriterThatDiesLeavesAnIncompleteRecordingNotAnError) {
  std::string bytes;
  {
    RecordingWriter w(path("rec"), smallHeader());
    for (int i = 1; i <= 60000; ++i) w.step({i, i * 1e-3, {1, 2, 3}, {0, 0}, {0}, {}});
    // No close(): the process died; the destructor flushes what it had, without the end.
  }
  const Recording r = readRecording(path("rec"));
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.steps.size(), 60000u);
}

const scenario::Scenario& pickCylinder() {
  static const scenario::Scenario s = scenario::loadScenario("scenarios/pick_cylinder.yaml");
  return s;
}

// Records a real episode into `file`; returns its result.
runner::EpisodeResult recordEpisode(const std::string& file, uint64_t seed, int stride,
                                    runner::WorldSource world = runner::WorldSource::kPerception) {
  FileSink sink(file);
  Recorder recorder(sink, pickCylinder(), seed, world, {.stride = stride});
  runner::EpisodeResult r =
      runner::runEpisode(pickCylinder(), seed, {.capture = false, .world = world, .observer = &recorder});
  sink.close();
  return r;
}

TEST_F(RecordingTest, AnEpisodeRecordsEveryStepItsStagesAndItsResult) {
  const runner::EpisodeResult result = recordEpisode(path("rec"), 4, 1);
  const Recording r = readRecording(path("rec"));
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.header["seed"], 4);
  EXPECT_EQ(r.header["scenario_name"], "pick_cylinder");
  EXPECT_EQ(r.header["model_sha256"].get<std::string>().size(), 64u);
  // The initial state and every control step, one millisecond apart, ending where the episode did.
  ASSERT_GT(r.steps.size(), 1000u);
  EXPECT_EQ(r.steps.front().step, 0);
  for (std::size_t i = 1; i < r.steps.size(); ++i) ASSERT_EQ(r.steps[i].step, r.steps[i - 1].step + 1);
  EXPECT_DOUBLE_EQ(r.steps.back().time, result.sim_time_s);
  for (std::size_t i = 0; i < result.final_qpos.size(); ++i) EXPECT_EQ(r.steps.back().qpos[i], result.final_qpos[i]);
  // Each executed stage began and ended, in order; the result is the episode's.
  const std::vector<StageSpan> spans = stageSpans(r);
  ASSERT_EQ(spans.size(), result.stages.size());
  for (std::size_t i = 0; i < spans.size(); ++i) {
    EXPECT_EQ(spans[i].name, result.stages[i].name);
    EXPECT_EQ(spans[i].t1, result.stages[i].end_s);
  }
  int trajectories = 0;
  for (const auto& e : r.events) trajectories += e["type"] == "trajectory";
  EXPECT_GE(trajectories, 3);  // to the pre-grasp, the approach, the lift
  EXPECT_EQ(r.events[r.events.size() - 2]["type"], "result");
  EXPECT_EQ(r.events[r.events.size() - 2]["outcome"], runner::outcomeName(result.outcome()));
  // While the gripper holds the can, both pads push on it.
  bool held = false;
  for (const StepState& s : r.steps) held |= s.pads[0].normal_force > 1.0 && s.pads[1].normal_force > 1.0;
  EXPECT_EQ(held, result.success());
}

// A disk that fills while recording (a file-size limit fails the write as a full disk does):
// the episode runs to its end, close() names the file, and what was written stays readable.
TEST_F(RecordingTest, AFullDiskStopsTheRecordingNotTheEpisode) {
  rlimit before{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = before;
  small.rlim_cur = 1000 * 1024;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  FileSink sink(path("rec"));
  Recorder recorder(sink, pickCylinder(), 4, runner::WorldSource::kGroundTruth);
  const runner::EpisodeResult r = runner::runEpisode(
      pickCylinder(), 4, {.capture = false, .world = runner::WorldSource::kGroundTruth, .observer = &recorder});
  std::string error;
  try {
    sink.close();
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(r.success()) << r.message();
  EXPECT_NE(error.find(path("rec") + ": error: cannot write the recording"), std::string::npos) << error;
  const Recording partial = readRecording(path("rec"));
  EXPECT_FALSE(partial.complete);
  EXPECT_GT(partial.steps.size(), 100u);
  EXPECT_LE(fs::file_size(path("rec")), 1000u * 1024);
}

TEST_F(RecordingTest, VerifyMatchesARecordingBitForBitAndNamesTheFirstDifference) {
  recordEpisode(path("every"), 5, 1);
  recordEpisode(path("tenth"), 5, 10, runner::WorldSource::kGroundTruth);
  const Recording every = readRecording(path("every"));
  const VerifyResult same = verifyRecording(every, pickCylinder());
  EXPECT_TRUE(same.identical) << same.difference;
  EXPECT_EQ(same.steps_compared, every.steps.size());
  const Recording tenth = readRecording(path("tenth"));
  EXPECT_EQ(tenth.header["world_model"], "ground_truth");
  EXPECT_LT(tenth.steps.size(), every.steps.size() / 5);
  EXPECT_TRUE(verifyRecording(tenth, pickCylinder()).identical);

  // One bit of one joint of one step: found, at that step, with the joint's name.
  Recording changed = every;
  const std::size_t at = changed.steps.size() / 2;
  const int elbow = 2;  // the arm's third qpos
  const std::size_t adr = changed.header["arm_qpos"][elbow].get<std::size_t>();
  changed.steps[at].qpos[adr] = std::nextafter(changed.steps[at].qpos[adr], 10.0);
  const VerifyResult v = verifyRecording(changed, pickCylinder());
  EXPECT_FALSE(v.identical);
  EXPECT_EQ(v.steps_compared, at);
  EXPECT_NE(v.difference.find("step " + std::to_string(changed.steps[at].step)), std::string::npos) << v.difference;
  EXPECT_NE(v.difference.find("qpos[" + std::to_string(adr) + "] 'elbow_joint'"), std::string::npos) << v.difference;

  // Another seed's recording is not this one.
  Recording other = every;
  other.header["seed"] = 6;
  EXPECT_FALSE(verifyRecording(other, pickCylinder()).identical);
}

TEST_F(RecordingTest, ReplayRendersAVideoThatDecodesAndAKeyframeSheet) {
  recordEpisode(path("rec"), 3, 5, runner::WorldSource::kGroundTruth);
  const Recording rec = readRecording(path("rec"));
  Replay replay(rec, pickCylinder(), {.camera = "overview", .width = 320, .height = 240, .fps = 10});
  EXPECT_EQ(replay.modelSha256(), rec.header["model_sha256"]);
  const std::size_t frames = replay.writeVideo(path("v.mp4"));
  const double span = rec.steps.back().time - rec.steps.front().time;
  EXPECT_EQ(frames, static_cast<std::size_t>(std::floor(span * 10)) + 1 + 10);
  cv::VideoCapture in(path("v.mp4"), cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 240);
  EXPECT_EQ(static_cast<std::size_t>(in.get(cv::CAP_PROP_FRAME_COUNT)), frames);
  // The arm moves: the first and a middle frame differ, two renders of one state do not.
  cv::Mat first, middle;
  in >> first;
  for (std::size_t i = 1; i < frames / 2; ++i) in >> middle;
  EXPECT_GT(cv::norm(first, middle, cv::NORM_L1) / first.total(), 1.0);
  EXPECT_EQ(cv::norm(replay.render(7, false), replay.render(7, false), cv::NORM_L1), 0.0);

  replay.writeKeyframes(path("keys.png"));
  const cv::Mat sheet = cv::imread(path("keys.png"));
  const std::size_t keys = stageSpans(rec).size() + 1;
  EXPECT_EQ(sheet.cols, 4 * 320);
  EXPECT_EQ(sheet.rows, static_cast<int>((keys + 3) / 4) * (240 + 22));
  writeMotionPlot(rec, path("plot.png"));
  EXPECT_FALSE(cv::imread(path("plot.png")).empty());
  // A planned point must hold the time and the arm's angles and velocities: a short one is an
  // error, not a read past its end.
  Recording short_point = rec;
  bool cut = false;
  for (nlohmann::json& e : short_point.events) {
    if (e.value("type", "") != "trajectory" || cut) continue;
    e["points"][0].erase(e["points"][0].size() - 1);
    cut = true;
  }
  ASSERT_TRUE(cut);
  EXPECT_THROW(writeMotionPlot(short_point, path("plot2.png")), std::invalid_argument);
  writeJointCsv(rec, path("j.csv"));
  std::ifstream csv(path("j.csv"));
  std::string line;
  std::size_t rows = 0;
  std::getline(csv, line);
  EXPECT_NE(line.find("qpos:elbow_joint"), std::string::npos);
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, rec.steps.size());

  EXPECT_THROW(Replay(rec, pickCylinder(), {.camera = "no_such_camera"}), std::invalid_argument);
}

}  // namespace
}  // namespace graspsim::record
