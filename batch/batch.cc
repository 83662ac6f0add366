#include "batch/batch.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "batch/job_line.h"
#include "results/outputs.h"
#include "results/stats.h"
#include "results/summary.h"

namespace graspsim::batch {

using results::percent;
using results::Records;
using suite::BatchEntry;
using suite::BatchInputs;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr const char* kEpisodes = "episodes.jsonl";
constexpr std::size_t kStderrTail = 2000;  // bytes of a failed child's stderr kept in its record

// Ctrl-C presses and SIGTERMs (a cluster's time limit, `kill`), and the last of them: the only
// state a handler may touch.
volatile std::sig_atomic_t g_interrupts = 0, g_signal = 0;
void onInterrupt(int sig) {
  g_interrupts = g_interrupts + 1;
  g_signal = sig;
}

struct Job {
  const BatchEntry* entry = nullptr;
  uint64_t seed = 0;
  std::string dir;  // relative to the batch directory: <name>/<seed>
};

std::string readTail(const fs::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(std::max<std::streamoff>(0, size - static_cast<std::streamoff>(bytes)));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The episodes file: appended one record per line, each in one write; a failed write is cut
// back so that the file stays whole lines of JSON (a full disk loses the record, not the file).
class EpisodeLog {
 public:
  explicit EpisodeLog(const fs::path& file) : file_(file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(file.string() + ": error: cannot open for writing: " + std::strerror(errno));
  }
  ~EpisodeLog() { ::close(fd_); }
  EpisodeLog(const EpisodeLog&) = delete;
  EpisodeLog& operator=(const EpisodeLog&) = delete;

  void append(const json& record) {
    const std::string line = record.dump() + "\n";
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    const ssize_t n = ::write(fd_, line.data(), line.size());
    if (n != static_cast<ssize_t>(line.size())) {
      const std::string why = n < 0 ? std::strerror(errno) : "short write (disk full?)";
      if (before >= 0 && ::ftruncate(fd_, before) != 0) {
        // Nothing more to do: the next resume drops a partial last line.
      }
      throw std::runtime_error(file_.string() + ": error: cannot append a record: " + why);
    }
  }

 private:
  fs::path file_;
  int fd_ = -1;
};

// Records of a previous run of this batch directory; drops a partial last line (a batch
// killed while writing) by truncating the file to its last whole line.
std::vector<json> readRecords(const fs::path& file) {
  std::vector<json> records;
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::streamoff good = 0;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const bool complete = !in.eof();  // getline stopped at a newline
    try {
      if (!complete) throw std::runtime_error("no newline");
      records.push_back(json::parse(line));
      good = in.tellg();
    } catch (const std::exception&) {
      if (complete && in.peek() != EOF) {
        throw std::runtime_error(file.string() + ":" + std::to_string(number) + ": error: not a JSON record");
      }
      break;  // the last line, cut short
    }
  }
  in.close();
  if (fs::file_size(file) != static_cast<std::uintmax_t>(good))
    fs::resize_file(file, static_cast<std::uintmax_t>(good));
  return records;
}

// The compute time of each leaf stage of a task tree (result.json's "task"), with its path
// ("pick/grasp/close gripper"), in the tree's order. Containers' times are their children's.
void stageTimes(const json& node, const std::string& parent, json& out) {
  const std::string path = parent.empty() ? node.value("name", "") : parent + "/" + node.value("name", "");
  const json children = node.value("children", json::array());
  if (children.empty() && node.contains("time_ms")) out.push_back({{"stage", path}, {"ms", node.at("time_ms")}});
  for (const json& child : children) stageTimes(child, path, out);
}

// The record of an episode that ran to its end: its result.json less the task tree and the
// perception details, with the compute times of its phases and of its task's stages.
json recordFrom(const Job& job, const fs::path& dir, double wall_s) {
  std::ifstream in(dir / "result.json");
  const json r = json::parse(in);
  json rec = {{"scenario", job.entry->name},
              {"file", job.entry->file},
              {"sha256", job.entry->sha256},
              {"inputs_sha256", job.entry->inputs_sha256},
              {"seed", job.seed},
              {"outcome", r.at("outcome")},
              {"success", r.at("success")},
              {"failure", r.value("failure", json())},
              {"sim_time_s", r.at("sim_time_s")},
              {"wall_time_s", r.value("wall_time_s", wall_s)},
              {"metrics", r.value("metrics", json::object())},
              {"attempts", r.value("attempts", json::array())},
              {"timings_ms", r.value("timings_ms", json::object())},
              {"stage_ms", json::array()},
              {"dir", job.dir}};
  if (r.contains("task") && r.at("task").is_object()) stageTimes(r.at("task"), "", rec["stage_ms"]);
  if (r.contains("plugins")) rec["plugins"] = r.at("plugins");  // the scenario's observers' metrics
  return rec;
}

json processFailure(const Job& job, const std::string& outcome, json failure, double wall_s, const fs::path& dir) {
  failure["layer"] = "process";
  failure["stage"] = "";
  failure["stderr_tail"] = readTail(dir / "stderr.txt", kStderrTail);
  return {
      {"scenario", job.entry->name},
      {"file", job.entry->file},
      {"sha256", job.entry->sha256},
      {"inputs_sha256", job.entry->inputs_sha256},
      {"seed", job.seed},
      {"outcome", outcome},
      {"success", false},
      {"failure", failure},
      {"sim_time_s", 0.0},
      {"wall_time_s", wall_s},
      {"metrics", json::object()},
      {"attempts", json::array()},
      {"dir", job.dir}};
}

const char* keepName(Keep keep) {
  switch (keep) {
    case Keep::kAll:
      return "all";
    case Keep::kFailures:
      return "failures";
    case Keep::kNone:
      return "none";
  }
  return "failures";
}

// A worker process (`graspsim worker`): reads one job a line on stdin (batch/job_line.h), runs the
// episode into its directory, answers a line on stdout. Episodes run one after the other in it,
// so process start-up and the renderer's warm-up are paid once per worker, not per episode.
struct Worker {
  pid_t pid = -1;
  int to = -1, from = -1;  // its stdin, its stdout
  std::string pending;     // what it wrote that is not a whole line yet
  std::optional<Job> job;  // the episode it runs
  Clock::time_point start;
  bool timed_out = false;         // sent kHungSignal at the timeout
  Clock::time_point timed_out_at;
  bool killed = false;            // sent SIGKILL
};

Worker startWorker(const BatchOptions& options) {
  int in[2], out[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("cannot start a worker: pipe: ") + std::strerror(errno));
  }
  // Built before the fork: the child only execs.
  std::vector<const char*> argv = {options.program.c_str(), "worker", "--keep", keepName(options.keep), "--record",
                                   keepName(options.record)};
  if (options.oracle) argv.push_back("--oracle");
  for (const std::string& f : options.plugin_files) {
    argv.push_back("--plugin");
    argv.push_back(f.c_str());
  }
  argv.push_back(nullptr);
  const pid_t batch_pid = ::getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a worker: fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);          // a killed batch takes its episodes with it
    if (::getppid() != batch_pid) ::_exit(127);  // the batch died before that took effect
    ::dup2(in[0], STDIN_FILENO);
    ::dup2(out[1], STDOUT_FILENO);
    ::signal(SIGINT, SIG_IGN);  // Ctrl-C and SIGTERM are the batch's: the episode finishes, or is killed
    ::signal(SIGTERM, SIG_IGN);
    ::execv(options.program.c_str(), const_cast<char* const*>(argv.data()));
    std::fprintf(stderr, "graspsim batch: cannot run %s: %s\n", options.program.c_str(), std::strerror(errno));
    ::_exit(127);
  }
  ::close(in[0]);
  ::close(out[1]);
  Worker w;
  w.pid = pid;
  w.to = in[1];
  w.from = out[0];
  return w;
}

// An idle worker exits at the end of its input.
void stopWorker(Worker& w) {
  ::close(w.to);
  ::close(w.from);
  ::waitpid(w.pid, nullptr, 0);
  w.pid = -1;
}

// Hands `job` to an idle worker; false when the worker is gone (its pipe is closed).
bool assign(Worker& w, const Job& job, const fs::path& out) {
  const fs::path dir = out / job.dir;
  fs::create_directories(dir);
  const std::string line = formatJobLine({job.seed, dir.string(), job.entry->file});
  if (::write(w.to, line.data(), line.size()) != static_cast<ssize_t>(line.size())) return false;
  w.job = job;
  w.start = Clock::now();
  w.timed_out = false;
  return true;
}

class Progress {
 public:
  // `resumed`: episodes done by an earlier run; they count as done, not in the rate.
  Progress(std::size_t total, std::size_t resumed, bool quiet)
      : total_(total), resumed_(resumed), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}

  void update(std::size_t done, int successes, bool force = false) {
    if (quiet_ || total_ == 0 || (force && printed_ && done == last_done_)) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t step = std::max<std::size_t>(1, total_ / 20);  // 5%
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool due = tty_ ? force || done != last_done_ || since >= 0.5  // a live bar
                          : force || done / step != last_done_ / step || since >= 10.0;
    if (!due) return;
    last_ = now;
    last_done_ = done;
    printed_ = true;
    const auto [lo, hi] = results::wilsonInterval(successes, static_cast<int>(done));
    const double rate = elapsed > 0 ? static_cast<double>(done - std::min(done, resumed_)) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    char line[200];
    std::snprintf(line, sizeof line,
                  "%zu/%zu done, %d successes (%s, 95%% CI %s-%s), %.2f episodes/s, ETA %.0f s", done, total_,
                  successes, done ? percent(static_cast<double>(successes) / done).c_str() : "-", percent(lo).c_str(),
                  percent(hi).c_str(), rate, eta);
    if (!tty_) {
      std::cerr << "batch: " << line << "\n" << std::flush;
      return;
    }
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = kWidth * done / total_;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << line
              << "\033[K" << std::flush;
  }
  void finish() {
    if (!quiet_ && tty_) std::cerr << "\n";
  }

 private:
  std::size_t total_, resumed_;
  bool quiet_, tty_;
  Clock::time_point start_ = Clock::now(), last_ = Clock::now();
  std::size_t last_done_ = 0;
  bool printed_ = false;
};

// A reason not to start the batch; what() is the whole message.
class Refusal : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The records of an earlier run of this directory, when resumed, each checked against this
// run: the same scenario file, the same files it reads, the same world model. Throws Refusal.
Records previousRecords(const BatchInputs& inputs, const BatchOptions& options, const fs::path& log_file,
                        const std::string& world_model) {
  Records records;
  if (!fs::exists(log_file) || fs::file_size(log_file) == 0) return records;
  if (!options.resume) {
    throw Refusal(log_file.string() + ": error: the directory holds another batch's results; pass --resume to " +
                  "continue it, or choose another --out");
  }
  std::map<std::string, const BatchEntry*> by_name;
  for (const BatchEntry& e : inputs.entries) by_name[e.name] = &e;
  for (json& r : readRecords(log_file)) {
    const std::string name = r.at("scenario").get<std::string>();
    const uint64_t seed = r.at("seed").get<uint64_t>();
    const auto it = by_name.find(name);
    if (it != by_name.end() && r.at("sha256") != it->second->sha256) {
      throw Refusal(it->second->file + ": error: the scenario changed since " + log_file.string() +
                    " was written (sha256 " + r.at("sha256").get<std::string>().substr(0, 12) + " then, " +
                    it->second->sha256.substr(0, 12) + " now); resume only an unchanged batch");
    }
    if (it != by_name.end() && r.contains("inputs_sha256") && r.at("inputs_sha256") != it->second->inputs_sha256) {
      throw Refusal(it->second->file +
                    ": error: a file the episodes read (the robot model, an object's mesh or a --plugin file) "
                    "changed since " + log_file.string() + " was written; resume only an unchanged batch");
    }
    if (r.value("world_model", world_model) != world_model) {
      throw Refusal(log_file.string() + ": error: its episodes ran with the world model " +
                    r.value("world_model", "") + ", this run would use " + world_model +
                    "; resume with the same --oracle setting");
    }
    records[{name, seed}] = std::move(r);
  }
  return records;
}

// The record of an episode whose worker died before it answered: killed at the timeout (hung),
// by a signal (crashed), or exited (error).
json deathRecord(const Job& job, int status, bool timed_out, double timeout_s, double wall_s, const fs::path& dir) {
  if (timed_out) {
    std::string message = "killed after the episode timeout of " + std::to_string(timeout_s) + " s";
    const std::string tail = readTail(dir / "stderr.txt", kStderrTail);
    if (const std::size_t at = tail.rfind(kHungInPlugin); at != std::string::npos) {
      const std::size_t from = at + std::string_view("graspsim: hung ").size();
      message += " " + tail.substr(from, tail.find('\n', from) - from);  // "in plugin FILE (WHAT)"
    }
    return processFailure(job, "hung", {{"reason", "timeout"}, {"message", message}}, wall_s, dir);
  }
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return processFailure(
        job, "crashed",
        {{"reason", "signal"},
         {"signal", sig},
         {"message", "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")"}},
        wall_s, dir);
  }
  return processFailure(job, "error",
                        {{"reason", "exit_code"},
                         {"exit_code", WIFEXITED(status) ? WEXITSTATUS(status) : -1},
                         {"message", "the episode's process exited before it wrote a result"}},
                        wall_s, dir);
}

// Ctrl-C and SIGTERM counted for the batch's life (onInterrupt); SIGPIPE ignored while workers
// run, SIGXFSZ until the summary is written.
class Signals {
 public:
  Signals() {
    g_interrupts = 0;
    g_signal = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
    ::signal(SIGPIPE, SIG_IGN);  // a worker that died is noticed on its pipe, not by a signal
    ::signal(SIGXFSZ, SIG_IGN);  // a file-size limit fails the write (EFBIG), as a full disk does
  }
  ~Signals() { ::signal(SIGXFSZ, SIG_DFL); }  // a full disk failed the summary, not a signal
  Signals(const Signals&) = delete;
  Signals& operator=(const Signals&) = delete;

  // The workers are gone: signals are the caller's again.
  void workersDone() {
    ::signal(SIGPIPE, SIG_DFL);
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }

 private:
  struct sigaction previous_int_ {}, previous_term_ {};
};

// Hands the queue's jobs to up to options.workers worker processes, one at a time each, and
// logs each episode's record as it ends, until the queue is done, a signal stops it or the log
// cannot be written.
class Scheduler {
 public:
  Scheduler(const BatchOptions& options, const fs::path& out, const std::string& world_model, EpisodeLog& log,
            Records& records, Progress& progress, int successes)
      : options_(options),
        out_(out),
        world_model_(world_model),
        log_(log),
        records_(records),
        progress_(progress),
        successes_(successes) {}

  void run(std::deque<Job> queue) {
    queue_ = std::move(queue);
    while (handingOut() || busy()) {
      startWorkers();
      for (Worker& w : workers_) {
        if (!w.job && w.pid > 0 && handingOut() && assign(w, queue_.front(), out_)) queue_.pop_front();
      }
      if (g_interrupts >= 2 && !killed_) {  // a second Ctrl-C or SIGTERM: stop the running episodes too
        for (Worker& w : workers_) {
          if (w.job) ::kill(w.pid, SIGKILL);
        }
        killed_ = true;
      }
      serviceWorkers();
      workers_.erase(std::remove_if(workers_.begin(), workers_.end(), [](const Worker& w) { return w.pid <= 0; }),
                     workers_.end());
    }
    for (Worker& w : workers_) stopWorker(w);
  }

  int ran() const { return ran_; }
  int successes() const { return successes_; }
  const std::string& error() const { return error_; }  // why it stopped early, or empty
  void setError(const std::string& error) {
    if (error_.empty()) error_ = error;
  }

 private:
  bool handingOut() const { return !queue_.empty() && g_interrupts == 0 && error_.empty(); }
  bool busy() const {
    return std::any_of(workers_.begin(), workers_.end(), [](const Worker& w) { return w.job.has_value(); });
  }

  // Starts workers while there are more jobs than idle workers.
  void startWorkers() {
    const auto idle = [&] {
      return static_cast<std::size_t>(
          std::count_if(workers_.begin(), workers_.end(), [](const Worker& w) { return !w.job; }));
    };
    while (handingOut() && idle() < queue_.size() && workers_.size() < static_cast<std::size_t>(options_.workers)) {
      try {
        workers_.push_back(startWorker(options_));
      } catch (const std::exception& e) {
        error_ = e.what();
      }
    }
  }

  // Waits up to 20 ms for the workers, kills the ones past the timeout, reads their answers and
  // notices the ones that died.
  void serviceWorkers() {
    std::vector<pollfd> fds;
    for (const Worker& w : workers_) fds.push_back({w.pid > 0 ? w.from : -1, POLLIN, 0});
    ::poll(fds.data(), fds.size(), 20);
    for (std::size_t i = 0; i < workers_.size(); ++i) {
      Worker& w = workers_[i];
      if (w.pid <= 0) continue;
      if (w.job && !w.timed_out && secondsSince(w.start) > options_.timeout_s) {
        ::kill(w.pid, kHungSignal);  // it names the plugin it is stuck in, then dies
        w.timed_out = true;
        w.timed_out_at = Clock::now();
      }
      if (w.timed_out && !w.killed && secondsSince(w.timed_out_at) > kHungGraceS) {
        ::kill(w.pid, SIGKILL);
        w.killed = true;
      }
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[256];
      const ssize_t n = ::read(w.from, buf, sizeof buf);
      if (n > 0) {
        w.pending.append(buf, static_cast<std::size_t>(n));
        readAnswers(w);
      } else {
        reap(w);
      }
    }
  }

  // Each whole line the worker wrote ends its job: "done" (its result.json is the record), or
  // why it could not run the episode.
  void readAnswers(Worker& w) {
    std::size_t eol;
    while ((eol = w.pending.find('\n')) != std::string::npos && w.job) {
      const std::string answer = w.pending.substr(0, eol);
      w.pending.erase(0, eol + 1);
      const Job job = *w.job;
      w.job.reset();
      const fs::path dir = out_ / job.dir;
      const double wall_s = secondsSince(w.start);
      json record;
      try {
        if (answer != kJobDone) throw std::runtime_error(answer);
        record = recordFrom(job, dir, wall_s);
      } catch (const std::exception& e) {
        const std::string why = std::string("the episode wrote no result: ") + e.what();
        record = processFailure(job, "error", {{"reason", "no_result"}, {"message", why}}, wall_s, dir);
      }
      finish(job, std::move(record));
    }
  }

  // The worker is gone: a crash, the timeout's SIGKILL or the user's second Ctrl-C.
  void reap(Worker& w) {
    int status = 0;
    ::close(w.to);
    ::close(w.from);
    ::waitpid(w.pid, &status, 0);
    w.pid = -1;
    if (!w.job || (killed_ && !w.timed_out)) return;  // stopped by the user: no record
    const Job job = *w.job;
    w.job.reset();
    finish(job, deathRecord(job, status, w.timed_out, options_.timeout_s, secondsSince(w.start), out_ / job.dir));
  }

  void finish(const Job& job, json record) {
    const bool ok = record.at("success").get<bool>();
    record["world_model"] = world_model_;
    try {
      log_.append(record);
    } catch (const std::exception& e) {
      error_ = e.what();  // stop handing out seeds; what is written stays valid
      return;
    }
    ++ran_;
    successes_ += ok ? 1 : 0;
    records_[{job.entry->name, job.seed}] = std::move(record);
    progress_.update(records_.size(), successes_);
  }

  static double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  const BatchOptions& options_;
  const fs::path out_;
  const std::string world_model_;
  EpisodeLog& log_;
  Records& records_;
  Progress& progress_;
  std::deque<Job> queue_;
  std::vector<Worker> workers_;
  int successes_ = 0, ran_ = 0;
  std::string error_;
  bool killed_ = false;
};

}  // namespace

int runBatch(const BatchInputs& inputs, const BatchOptions& options) {
  const fs::path out(options.out);
  const fs::path log_file = out / kEpisodes;
  const std::string world_model = options.oracle ? "ground_truth" : "perception";
  Records records;
  try {
    fs::create_directories(out);
    records = previousRecords(inputs, options, log_file, world_model);
  } catch (const Refusal& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << out.string() << ": error: " << e.what() << "\n";
    return 2;
  }

  std::deque<Job> queue;  // what the records lack, in (scenario, seed) order
  std::size_t total = 0;
  int successes = 0;
  for (const BatchEntry& e : inputs.entries) {
    for (uint64_t seed : e.seeds) {
      ++total;
      const auto it = records.find({e.name, seed});
      if (it == records.end()) {
        queue.push_back({&e, seed, e.name + "/" + std::to_string(seed)});
      } else {
        successes += it->second.at("success").get<bool>() ? 1 : 0;
      }
    }
  }
  const std::size_t resumed = total - queue.size();
  if (resumed > 0 && !options.quiet) std::cerr << "batch: resuming, " << resumed << " of " << total << " done before\n";

  std::unique_ptr<EpisodeLog> log;
  try {
    log = std::make_unique<EpisodeLog>(log_file);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  Signals signals;
  const auto batch_start = Clock::now();
  Progress progress(total, resumed, options.quiet);
  Scheduler scheduler(options, out, world_model, *log, records, progress, successes);
  scheduler.run(std::move(queue));
  signals.workersDone();
  progress.update(records.size(), scheduler.successes(), true);
  progress.finish();

  const results::RunInfo run{options.workers, std::chrono::duration<double>(Clock::now() - batch_start).count(),
                             scheduler.ran(), options.shard, {}, options.oracle, options.plugins};
  json summary;
  try {
    summary = results::writeResults(inputs, records, run, out, options.files);
  } catch (const std::exception& e) {
    scheduler.setError(e.what());
    summary = results::summarise(inputs, records, run);
  }
  if (!options.quiet) {
    std::cout << results::summaryTable(summary) << "-> " << log_file.string() << ", " << (out / "summary.json").string()
              << ", " << (options.files.html.empty() ? (out / "report.html").string() : options.files.html) << "\n";
  }
  if (!scheduler.error().empty()) {
    std::cerr << scheduler.error() << "\n";
    return 2;
  }
  if (g_interrupts > 0) return 128 + g_signal;  // 130 for Ctrl-C, 143 for SIGTERM
  return 0;
}

}  // namespace graspsim::batch
