#include "extensions/grasp_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/json_reader.h"
#include "perception/ply_io.h"

namespace graspsim::extensions {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxAnswer = 64u << 20;  // bytes of one answer line

json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.w(), q.x(), q.y(), q.z()};
}
json pose(const Eigen::Isometry3d& X) {
  return {{"position", vec(X.translation())}, {"quaternion_wxyz", quaternion(X.linear())}};
}
const char* shapeName(Shape s) { return s == Shape::kCylinder ? "cylinder" : "box"; }

json detectionJson(const Detection& d) {
  return {{"shape", shapeName(d.shape)},       {"center", vec(d.center)},
          {"quaternion_wxyz", quaternion(d.axes)}, {"size", vec(d.size)},
          {"confidence", d.confidence},        {"cluster", d.cluster},
          {"model", d.model}};
}

std::string errnoText(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

// The child process of one command: started on the first request, and again after it died or
// was killed. Requests are one at a time.
class Channel {
 public:
  Channel(std::vector<std::string> command, double timeout_s)
      : command_(std::move(command)), timeout_s_(timeout_s) {}
  ~Channel() {
    stop();
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  std::mutex mutex;  // held for a request

  // A file the process may read, in this channel's own temporary folder.
  std::string file(const std::string& name) {
    if (dir_.empty()) {
      std::string pattern = (fs::temp_directory_path() / "graspsim-grasps-XXXXXX").string();
      if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error(errnoText("cannot make a temporary folder"));
      dir_ = pattern;
    }
    return (fs::path(dir_) / name).string();
  }

  // Writes `line` and reads the answer's line; throws std::runtime_error naming what happened.
  std::string ask(const std::string& line) {
    if (pid_ < 0) start();
    const Clock::time_point deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s_));
    send(line + "\n", deadline);
    return receive(deadline);
  }

 private:
  void start() {
    int sv[2], err[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) throw std::runtime_error(errnoText("socketpair"));
    if (::pipe2(err, O_CLOEXEC) != 0) throw std::runtime_error(errnoText("pipe"));
    std::vector<char*> argv;  // built before the fork: the child only execs
    for (std::string& word : command_) argv.push_back(word.data());
    argv.push_back(nullptr);
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(errnoText("fork"));
    if (pid == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // it dies with graspsim
      if (::getppid() != parent) ::_exit(127);
      ::dup2(sv[1], STDIN_FILENO);
      ::dup2(sv[1], STDOUT_FILENO);
      ::signal(SIGPIPE, SIG_DFL);
      ::execvp(argv[0], argv.data());
      const int e = errno;
      const ssize_t ignored = ::write(err[1], &e, sizeof e);
      (void)ignored;
      ::_exit(127);
    }
    ::close(sv[1]);
    ::close(err[1]);
    int exec_errno = 0;
    const ssize_t n = ::read(err[0], &exec_errno, sizeof exec_errno);  // EOF: exec succeeded
    ::close(err[0]);
    fd_ = sv[0];
    pid_ = pid;
    buffer_.clear();
    if (n == static_cast<ssize_t>(sizeof exec_errno)) {
      stop();
      throw std::runtime_error("cannot start '" + command_.front() + "': " + std::strerror(exec_errno));
    }
  }

  // Kills the child (if it runs) and reaps it; returns how it ended.
  std::string stop() {
    if (pid_ < 0) return "";
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    ::close(fd_);
    pid_ = -1;
    fd_ = -1;
    if (WIFSIGNALED(status) && WTERMSIG(status) != SIGKILL) return std::string("killed by ") + strsignal(WTERMSIG(status));
    if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
    return "ended";
  }

  // How it ended, when it closed its end: reaped without a kill if it is gone.
  std::string ended() {
    int status = 0;
    pid_t got = 0;
    for (int i = 0; i < 100 && (got = ::waitpid(pid_, &status, WNOHANG)) == 0; ++i) ::usleep(1000);
    if (got != pid_) return stop();
    ::close(fd_);
    pid_ = -1;
    fd_ = -1;
    if (WIFSIGNALED(status)) return std::string("was killed by ") + strsignal(WTERMSIG(status));
    return "exited with status " + std::to_string(WEXITSTATUS(status));
  }

  int remainingMs(Clock::time_point deadline) const {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    return static_cast<int>(std::max<long long>(0, left));
  }

  [[noreturn]] void timedOut() {
    stop();
    throw std::runtime_error("did not answer within " + fmtSeconds(timeout_s_) + " (timeout_s); it was killed");
  }
  static std::string fmtSeconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%g s", s);
    return text;
  }

  void send(const std::string& bytes, Clock::time_point deadline) {
    std::size_t sent = 0;
    while (sent < bytes.size()) {
      pollfd p{fd_, POLLOUT, 0};
      const int ready = ::poll(&p, 1, remainingMs(deadline));
      if (ready == 0) timedOut();
      if (ready < 0 && errno == EINTR) continue;
      const ssize_t n = ::send(fd_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n < 0) throw std::runtime_error("stopped reading its requests: it " + ended());
      sent += static_cast<std::size_t>(n);
    }
  }

  std::string receive(Clock::time_point deadline) {
    for (;;) {
      if (const std::size_t end = buffer_.find('\n'); end != std::string::npos) {
        std::string line = buffer_.substr(0, end);
        buffer_.erase(0, end + 1);
        return line;
      }
      if (buffer_.size() > kMaxAnswer) {
        stop();
        throw std::runtime_error("answered more than 64 MB without a newline; it was killed");
      }
      pollfd p{fd_, POLLIN, 0};
      const int ready = ::poll(&p, 1, remainingMs(deadline));
      if (ready == 0) timedOut();
      if (ready < 0 && errno == EINTR) continue;
      char chunk[65536];
      const ssize_t n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
      if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
      if (n <= 0) throw std::runtime_error("ended before it answered: it " + ended());
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  std::vector<std::string> command_;
  double timeout_s_;
  pid_t pid_ = -1;
  int fd_ = -1;
  std::string buffer_;
  std::string dir_;
};

// One channel per command and timeout in this graspsim process, for its life.
std::shared_ptr<Channel> channelFor(const std::vector<std::string>& command, double timeout_s) {
  static std::mutex mutex;
  static std::map<std::pair<std::vector<std::string>, double>, std::shared_ptr<Channel>> channels;
  const std::lock_guard lock(mutex);
  std::shared_ptr<Channel>& c = channels[{command, timeout_s}];
  if (!c) c = std::make_shared<Channel>(command, timeout_s);
  return c;
}

json requestJson(const GraspRequest& r, uint64_t id, const std::string& cloud_file) {
  json detections = json::array(), cameras = json::array(), scene = json::array();
  for (const Detection& d : r.detections.objects) detections.push_back(detectionJson(d));
  for (const CameraView& c : r.cameras) {
    json j = pose(c.X_WC);
    j.update({{"name", c.name}, {"width", c.width}, {"height", c.height}, {"fx", c.fx}, {"fy", c.fy}, {"cx", c.cx},
              {"cy", c.cy}});
    cameras.push_back(j);
  }
  for (const SceneObject& o : r.scene) {
    json j = pose(o.pose);
    j.update({{"name", o.name}, {"shape", shapeName(o.shape)}, {"size", vec(o.size)}});
    scene.push_back(j);
  }
  const std::size_t cluster = static_cast<std::size_t>(r.target.cluster);
  return {{"protocol", "graspsim.grasps"},
          {"version", kGraspProtocolVersion},
          {"id", id},
          {"seed", r.seed},
          {"target_index", r.target_index},
          {"target", detectionJson(r.target)},
          {"target_points", cluster < r.detections.clusters.size() ? r.detections.clusters[cluster] : std::vector<int>{}},
          {"target_inliers", r.target.inliers},
          {"detections", detections},
          {"cloud", {{"file", cloud_file},
                     {"format", "ply binary_little_endian: float x y z [uchar red green blue], NaN where no point"},
                     {"points", r.cloud.size()},
                     {"width", r.cloud.width},
                     {"height", r.cloud.height}}},
          {"cameras", cameras},
          {"table", {{"height", r.table.height}, {"center", {r.table.center.x(), r.table.center.y()}},
                     {"size", {r.table.size.x(), r.table.size.y()}}}},
          {"scene", scene},
          {"gripper", {{"max_stroke", r.gripper.max_stroke}, {"finger_length", r.gripper.finger_length},
                       {"finger_width", r.gripper.finger_width}, {"finger_thickness", r.gripper.finger_thickness}}},
          {"robot_base", pose(r.robot_base)}};
}

// The answer's candidates, every field read through the JSON layer (common/json_reader).
std::vector<GraspCandidate> candidatesOf(const json& answer, uint64_t id, std::vector<std::string>& notes) {
  const common::JsonReader a(answer, "its answer to request " + std::to_string(id));
  a.requireObject();
  if (a.has("error")) throw std::runtime_error("answered an error: " + a.text("error"));
  if (a.count("id") != id) {
    a.fail("id", "must be " + std::to_string(id) + " (the request's), got " + common::describeJson(answer.at("id")));
  }
  if (a.has("notes")) {
    const json& n = answer.at("notes");
    if (!n.is_array() || !std::all_of(n.begin(), n.end(), [](const json& x) { return x.is_string(); }))
      a.fail("notes", "must be a list of strings, got " + common::describeJson(n));
    for (const json& x : n) notes.push_back(x.get<std::string>());
  }
  if (!a.has("candidates")) a.fail("candidates", "is missing: a list of candidates (or an 'error')");
  std::vector<GraspCandidate> out;
  for (const common::JsonReader& c : a.objects("candidates")) {
    const std::vector<double> p = c.numbers("position", 3), q = c.numbers("quaternion_wxyz", 4);
    const Eigen::Quaterniond rotation(q[0], q[1], q[2], q[3]);
    if (std::abs(rotation.norm() - 1.0) > 1e-3) c.fail("quaternion_wxyz", "must be a unit quaternion (w, x, y, z)");
    GraspCandidate g;
    g.pose.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    g.pose.linear() = rotation.normalized().toRotationMatrix();
    g.width = c.number("width");
    g.score = c.number("score");
    out.push_back(g);
  }
  return out;
}

class ProcessGraspGenerator : public GraspGenerator {
 public:
  explicit ProcessGraspGenerator(std::shared_ptr<Channel> channel) : channel_(std::move(channel)) {}

  std::vector<GraspCandidate> generate(const GraspRequest& request) override {
    const std::lock_guard lock(channel_->mutex);
    static uint64_t next_id = 0;  // under the channel's lock; ids need only differ per process
    const uint64_t id = ++next_id;
    const std::string cloud = channel_->file("cloud.ply");
    perception::writePly(cloud, request.cloud, true);
    const std::string line = channel_->ask(requestJson(request, id, cloud).dump());
    const json answer = json::parse(line, nullptr, false);
    if (answer.is_discarded()) {
      throw std::runtime_error("answered what is not a JSON line: '" + line.substr(0, 80) +
                               (line.size() > 80 ? "...'" : "'"));
    }
    std::vector<std::string> notes;
    std::vector<GraspCandidate> out;
    try {
      out = candidatesOf(answer, id, notes);
    } catch (const common::JsonInputError& e) {
      throw std::runtime_error(e.what());
    }
    for (std::string& n : notes) note(std::move(n));
    return out;
  }

 private:
  std::shared_ptr<Channel> channel_;
};

}  // namespace

std::string processName(const std::vector<std::string>& command) {
  std::string out;
  for (const std::string& word : command) {
    const std::string shown = word.find('/') == std::string::npos ? word : fs::path(word).filename().string();
    out += (out.empty() ? "" : " ") + shown;
  }
  return out;
}

std::unique_ptr<GraspGenerator> makeProcessGraspGenerator(const std::vector<std::string>& command, double timeout_s) {
  return std::make_unique<ProcessGraspGenerator>(channelFor(command, timeout_s));
}

}  // namespace graspsim::extensions
