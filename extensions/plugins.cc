// Loading plugins (include/graspsim/plugin.h), and the line a crash in a plugin's code leaves on
// stderr before the process dies of its signal.
#include "extensions/plugins.h"

#include <dlfcn.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>

#include <graspsim/plugin.h>

#include "common/sha256.h"
#include "extensions/registry_impl.h"

namespace graspsim {

namespace {

namespace fs = std::filesystem;

// Loaded ones, in load order (a deque: what loadPlugin returned stays where it is).
std::deque<PluginInfo>& plugins() {
  static std::deque<PluginInfo> loaded;
  return loaded;
}

[[noreturn]] void refuse(const std::string& file, const std::string& why) {
  throw InputError({file + ": error: " + why});
}

// "0.1.0" -> {0, 1}; {-1, -1} when it is not a version.
std::pair<int, int> majorMinor(const std::string& version) {
  int major = -1, minor = -1;
  if (std::sscanf(version.c_str(), "%d.%d", &major, &minor) != 2) return {-1, -1};
  return {major, minor};
}

// While graspsim is 0.x a minor version may break the API; from 1.0 a major version.
std::string versionMismatch(const std::string& built_against) {
  const auto [major, minor] = majorMinor(built_against);
  const bool same = major == GRASPSIM_VERSION_MAJOR && (major != 0 || minor == GRASPSIM_VERSION_MINOR);
  if (same) return "";
  return "it was built against graspsim " + built_against + " and this is graspsim " GRASPSIM_VERSION_STRING +
         " (while graspsim is 0.x, a plugin must be of its minor version): rebuild it";
}

std::atomic<const char*> running_plugin_code{nullptr};
std::atomic<int> crash_handler_depth{0};  // CrashHandlers alive

// "graspsim: crashed " + "in plugin FILE (WHAT)\n", from a signal handler.
void writeRunning(const char* prefix) {
  if (const char* line = running_plugin_code.load()) {
    ssize_t ignored = ::write(STDERR_FILENO, prefix, std::char_traits<char>::length(prefix));
    ignored = ::write(STDERR_FILENO, line, std::char_traits<char>::length(line));
    (void)ignored;
  }
}

void onCrash(int signal) {
  writeRunning("graspsim: crashed ");
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void onHung(int) {
  writeRunning("graspsim: hung ");
  std::raise(SIGKILL);
}

}  // namespace

const PluginInfo& loadPlugin(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) refuse(path, "no such plugin file");
  const std::string file = fs::canonical(path, ec).string();
  for (const PluginInfo& p : plugins()) {
    if (p.file == file) return p;
  }
  // RTLD_NOW: a symbol missing from this graspsim is an error now, not a crash later. Never
  // closed: its code runs until the process ends.
  void* handle = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) refuse(path, std::string("cannot load it as a shared library: ") + ::dlerror());
  using VersionFn = const char* (*)();
  using RegisterFn = void (*)(Registry&);
  const auto version_fn = reinterpret_cast<VersionFn>(::dlsym(handle, "graspsim_plugin_version"));
  const auto register_fn = reinterpret_cast<RegisterFn>(::dlsym(handle, "graspsim_plugin"));
  if (version_fn == nullptr || register_fn == nullptr) {
    refuse(path, std::string("not a graspsim plugin: it has no ") +
                     (version_fn == nullptr ? "graspsim_plugin_version" : "graspsim_plugin") +
                     " (define its entry points with GRASPSIM_PLUGIN(registry) { ... }, <graspsim/plugin.h>)");
  }
  PluginInfo info;
  info.file = file;
  info.built_against = version_fn();
  if (const std::string why = versionMismatch(info.built_against); !why.empty()) refuse(path, why);
  info.sha256 = common::sha256OfFile(file);
  extensions::startRegistering(registry(), file);
  {
    const extensions::RunningPluginCode running("registering", file);
    try {
      register_fn(registry());
    } catch (const std::exception& e) {
      extensions::dropRegistering(registry());
      refuse(path, std::string("registering failed: ") + e.what());
    } catch (...) {
      extensions::dropRegistering(registry());
      refuse(path, "registering threw something that is not a std::exception");
    }
  }
  for (const auto& [kind, name] : extensions::stopRegistering(registry())) {
    info.names.push_back(std::string(extensionKindName(kind)) + " '" + name + "'");
  }
  plugins().push_back(std::move(info));
  return plugins().back();
}

std::vector<PluginInfo> loadedPlugins() { return {plugins().begin(), plugins().end()}; }

namespace extensions {

CrashHandlers::CrashHandlers() : outermost_(crash_handler_depth.fetch_add(1) == 0) {
  if (!outermost_) return;
  struct sigaction ours {};
  ours.sa_handler = onCrash;
  sigemptyset(&ours.sa_mask);
  for (std::size_t i = 0; i < kCrashSignals.size(); ++i) ::sigaction(kCrashSignals[i], &ours, &saved_[i]);
}

CrashHandlers::~CrashHandlers() {
  if (outermost_) {
    for (std::size_t i = 0; i < kCrashSignals.size(); ++i) ::sigaction(kCrashSignals[i], &saved_[i], nullptr);
  }
  crash_handler_depth.fetch_sub(1);
}

RunningPluginCode::RunningPluginCode(const std::string& what, const std::string& origin)
    : line_("in plugin " + origin + " (" + what + ")\n"), previous_(running_plugin_code.exchange(line_.c_str())) {}

RunningPluginCode::~RunningPluginCode() { running_plugin_code.store(previous_); }

void nameHungPluginOn(int signal) {
  struct sigaction hung {};
  hung.sa_handler = onHung;
  sigemptyset(&hung.sa_mask);
  ::sigaction(signal, &hung, nullptr);
}

}  // namespace extensions
}  // namespace graspsim
