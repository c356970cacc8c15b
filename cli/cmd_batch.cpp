// nvd batch LIST.txt -o OUTDIR: `nvd reconstruct` over every input of a list, each in its own
// child process (this same executable), so one input's crash or hang cannot take the batch
// down. Resumable (finished outputs are skipped), parallel (--jobs), shardable (--shard i/n,
// for Slurm job arrays and Kubernetes Indexed Jobs: deploy/), with a per-input timeout and a
// summary table + CSV. docs/batch.md is the user's guide; its exit codes are in `nvd --help`.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli/command.h"
#include "cli/progress_display.h"
#include "core/error.h"
#include "core/number_text.h"
#include "io/output_file.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// Exit code when the batch ran to the end but some inputs failed or timed out (0: all ok or
// skipped; 1: the batch itself could not run; 128 + signal: stopped by SIGINT/SIGTERM).
constexpr int kSomeInputsFailed = 2;
// CLI11 reports command-line errors with codes 100..127; a child exiting with one means the
// reconstruct options after `--` are wrong, which would fail every other input the same way.
constexpr int kFirstUsageExitCode = 100;
constexpr int kLastUsageExitCode = 127;
// Longest output folder name: well under NAME_MAX (255) with room for ".partial-<pid>".
constexpr size_t kMaxNameLength = 150;

struct BatchArguments {
  std::string list, output, shard;
  int jobs = 1;
  double timeout = 0;
  bool quiet = false, json = false;
  std::vector<std::string> reconstruct_options;
};

struct Shard {
  int index = 0, count = 1;
  bool given = false;
};

struct BatchInput {
  size_t index = 0;  // position among the list's entries (blank lines and comments not counted)
  int line = 0;
  fs::path path;     // absolute, lexically normal: what the child is given
  std::string name;  // output folder and log name
};

// What the summary reports from a finished model.json.
struct ModelSummary {
  std::string input;
  size_t surfaces = 0, curves = 0, vertices = 0;
  std::optional<bool> solid_valid;
  std::optional<double> volume;
};

struct Outcome {
  std::string status = "not run";  // ok | failed | timeout | skipped | interrupted
  std::optional<int> exit_code;
  std::optional<double> seconds;
  std::string message;
  std::optional<ModelSummary> model;
};

volatile sig_atomic_t g_stop_signal = 0;

void rememberStopSignal(int signal_number) { g_stop_signal = signal_number; }

// No SA_RESTART: the wait loop's sleep returns early so the batch reacts at once.
void installStopHandlers() {
  struct sigaction action {};
  action.sa_handler = rememberStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string trim(const std::string& s) {
  const size_t first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}

bool parseNonNegativeInt(const std::string& text, int& value) {
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit)) return false;
  value = std::stoi(text);
  return true;
}

Shard parseShard(const std::string& text) {
  Shard shard;
  if (text.empty()) return shard;
  const size_t slash = text.find('/');
  const std::string usage = "--shard " + text + ": ";
  if (slash == std::string::npos || !parseNonNegativeInt(text.substr(0, slash), shard.index) ||
      !parseNonNegativeInt(text.substr(slash + 1), shard.count))
    throw nvd::Error(usage + "expected i/n with whole numbers, e.g. 0/4");
  if (shard.count < 1) throw nvd::Error(usage + "the shard count n must be at least 1");
  if (shard.index >= shard.count)
    throw nvd::Error(usage + "the shard index is 0-based and must be below n = " + std::to_string(shard.count));
  shard.given = true;
  return shard;
}

void checkArguments(const BatchArguments& a) {
  if (a.jobs < 1) throw nvd::Error("--jobs " + std::to_string(a.jobs) + ": must be at least 1");
  if (!(a.timeout >= 0)) throw nvd::Error("--timeout: must be 0 (none) or a positive number of seconds");
  for (const std::string& option : a.reconstruct_options) {
    const bool output_option = option == "-o" || option.rfind("--output", 0) == 0 ||
                               (option.size() > 2 && option[0] == '-' && option[1] == 'o');
    if (output_option)
      throw nvd::Error("reconstruct option '" + option +
                       "' after --: nvd batch chooses each input's output folder (OUTDIR/<name>)");
  }
}

// Duplicates are found by the file they name (symbolic links and `..` resolved) where it
// exists, by the normalized path otherwise.
std::string identityOf(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.string() : canonical.string();
}

std::vector<BatchInput> readInputList(const std::string& list_path) {
  std::error_code ec;
  if (!fs::exists(list_path, ec)) throw nvd::Error(list_path + ": file not found");
  if (fs::is_directory(list_path, ec)) throw nvd::Error(list_path + ": is a folder, expected a list file");
  std::ifstream in(list_path);
  if (!in) throw nvd::Error(list_path + ": cannot be read");
  const fs::path base = fs::absolute(fs::path(list_path)).parent_path();
  std::vector<BatchInput> inputs;
  std::map<std::string, int> first_line_of;
  std::string raw;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::string text = trim(raw);
    if (text.empty() || text[0] == '#') continue;  // only whole-line comments: paths may hold '#'
    BatchInput input;
    input.index = inputs.size();
    input.line = line;
    input.path = (fs::path(text).is_absolute() ? fs::path(text) : base / text).lexically_normal();
    const auto [it, inserted] = first_line_of.emplace(identityOf(input.path), line);
    if (!inserted)
      throw nvd::Error(list_path + ":" + std::to_string(line) + ": duplicate input " + input.path.string() +
                       " (first on line " + std::to_string(it->second) + ")");
    inputs.push_back(std::move(input));
  }
  if (in.bad()) throw nvd::Error(list_path + ": read error");
  if (inputs.empty()) throw nvd::Error(list_path + ": no inputs (only blank lines and # comments)");
  return inputs;
}

std::string safeComponent(const std::string& text) {
  std::string s;
  for (const char c : text) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  if (s.empty() || s[0] == '.') s = "_" + s;  // never hidden, never "." or ".."
  return s;
}

std::string hashSuffix(const std::string& text) {  // FNV-1a: stable across runs and machines
  uint32_t h = 2166136261u;
  for (const char c : text) h = (h ^ uint8_t(c)) * 16777619u;
  char buffer[9];
  std::snprintf(buffer, sizeof buffer, "%08x", h);
  return buffer;
}

// The input's stem preceded by its `depth` nearest folders, joined by '-'.
std::string nameAtDepth(const fs::path& path, size_t depth) {
  std::vector<std::string> folders;
  for (const auto& part : path.parent_path().relative_path()) folders.push_back(part.string());
  std::string name;
  for (size_t i = folders.size() - std::min(depth, folders.size()); i < folders.size(); ++i)
    name += safeComponent(folders[i]) + "-";
  return name + safeComponent(path.stem().string());
}

size_t folderCount(const fs::path& path) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& part : path.parent_path().relative_path()) ++n;
  return n;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Names are "<parent folder>-<stem>"; inputs whose names collide (compared ignoring case, for
// case-insensitive shared file systems) take more folders until they differ, and a hash of
// the path when folders cannot tell them apart. Depends only on the whole list's paths, never
// on order or sharding, so every shard of a list agrees on every name.
void assignNames(std::vector<BatchInput>& inputs) {
  std::vector<size_t> depth(inputs.size(), 1);
  auto build = [&](size_t i) {
    std::string name = nameAtDepth(inputs[i].path, depth[i]);
    if (name.size() > kMaxNameLength)
      name = name.substr(name.size() - kMaxNameLength) + "-" + hashSuffix(inputs[i].path.string());
    return name;
  };
  auto groups = [&] {
    std::map<std::string, std::vector<size_t>> by_name;
    for (size_t i = 0; i < inputs.size(); ++i) by_name[lowercase(inputs[i].name)].push_back(i);
    return by_name;
  };
  for (size_t i = 0; i < inputs.size(); ++i) inputs[i].name = build(i);
  for (bool deepened = true; deepened;) {
    deepened = false;
    for (const auto& [name, members] : groups()) {
      if (members.size() < 2) continue;
      for (size_t i : members)
        if (depth[i] < folderCount(inputs[i].path)) ++depth[i], deepened = true;
    }
    for (size_t i = 0; i < inputs.size(); ++i) inputs[i].name = build(i);
  }
  for (const auto& [name, members] : groups())
    if (members.size() > 1 || name == "logs")  // OUTDIR/logs holds the logs
      for (size_t i : members) inputs[i].name += "-" + hashSuffix(inputs[i].path.string());
  for (const auto& [name, members] : groups())
    if (members.size() > 1)
      throw nvd::Error(inputs[members[0]].path.string() + " and " + inputs[members[1]].path.string() +
                       ": cannot be given distinct output names");
}

std::vector<BatchInput> selectShard(const std::vector<BatchInput>& inputs, const Shard& shard) {
  std::vector<BatchInput> selected;
  for (const BatchInput& input : inputs)
    if (input.index % size_t(shard.count) == size_t(shard.index)) selected.push_back(input);
  return selected;
}

// A model.json that reconstruct finished (written last, then the folder renamed into place);
// anything unreadable or unfinished counts as not done.
std::optional<ModelSummary> readFinishedModel(const fs::path& model_json) {
  std::ifstream in(model_json);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.value("finished", false)) return std::nullopt;
    ModelSummary m;
    m.input = j.value("input", std::string());
    const nlohmann::json& counts = j.at("counts");
    m.surfaces = counts.at("surfaces").get<size_t>();
    m.curves = counts.at("curves").get<size_t>();
    m.vertices = counts.at("vertices").get<size_t>();
    if (j.contains("brep")) {
      m.solid_valid = j["brep"].at("valid").get<bool>();
      m.volume = j["brep"].at("volume").get<double>();
    }
    return m;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// Leftovers of a reconstruct that was killed before it could clean up (its folder is written
// as OUTDIR/<name>.partial-<pid> and renamed only when complete).
void removePartialFolders(const fs::path& outdir, const std::string& name) {
  std::error_code ec;
  const std::string prefix = name + ".partial-";
  for (const auto& entry : fs::directory_iterator(outdir, ec))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path(), ec);
}

// The child's one-line reason: its last "nvd: error:" line, else (a command-line error from
// CLI11, a crash) its last line that says something; the first line is the batch's own
// "# command" header.
std::string failureReason(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last, error;
  std::getline(in, line);
  while (std::getline(in, line)) {
    line = trim(line);
    if (line.empty() || line == "Run with --help for more information.") continue;
    last = line;
    if (line.rfind("nvd: error:", 0) == 0) error = line.substr(std::strlen("nvd: error:") + 1);
  }
  return error.empty() ? last : error;
}

class ChildProcess {
 public:
  ChildProcess(const BatchInput& input, const fs::path& outdir, const std::vector<std::string>& options) {
    const fs::path log = logPath(outdir, input.name);
    std::vector<std::string> args{executablePath(), "reconstruct", input.path.string(), "-o",
                                  (outdir / input.name).string()};
    args.insert(args.end(), options.begin(), options.end());
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw nvd::Error(log.string() + ": cannot be written: " + std::strerror(errno));
    std::string header = "#";  // how to rerun this input by hand
    for (const auto& arg : args) header += " " + arg;
    header += "\n";
    (void)!::write(fd, header.data(), header.size());
    try {
      pid_ = spawn(args, fd);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
    start_ = Clock::now();
  }

  double seconds() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // Kills the child's whole process group (anything it started goes too).
  void kill() const {
    if (::kill(-pid_, SIGKILL) != 0) ::kill(pid_, SIGKILL);
  }

  // The wait status once the child has ended; nothing while it runs.
  std::optional<int> poll(bool block) const {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, block ? 0 : WNOHANG);
    if (r == pid_) return status;
    // Not ours to wait for any more (cannot happen for our own children): report a plain end,
    // and finishedOutcome then trusts only a finished model.json.
    if (r < 0 && errno != EINTR) return 0;
    return std::nullopt;
  }

  static fs::path logPath(const fs::path& outdir, const std::string& name) { return outdir / "logs" / (name + ".log"); }

 private:
  // The running executable; /proc/self/exe also works after the file was replaced by a rebuild.
  static std::string executablePath() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("nvd") : p.string();
  }

  // Own process group (so a timeout kills everything the child started, and a terminal's
  // Ctrl-C reaches only the batch, which stops children itself), default signal handling,
  // stdin from /dev/null, stdout and stderr to the log.
  static pid_t spawn(const std::vector<std::string>& args, int log_fd) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, log_fd, 1);
    posix_spawn_file_actions_adddup2(&actions, log_fd, 2);
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    posix_spawnattr_setpgroup(&attributes, 0);
    sigset_t none, defaults;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    sigemptyset(&defaults);
    sigaddset(&defaults, SIGINT);
    sigaddset(&defaults, SIGTERM);
    sigaddset(&defaults, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &defaults);
    pid_t pid = 0;
    const int error = posix_spawn(&pid, "/proc/self/exe", &actions, &attributes, argv.data(), environ);
    posix_spawnattr_destroy(&attributes);
    posix_spawn_file_actions_destroy(&actions);
    if (error != 0) throw nvd::Error(args[0] + ": cannot start reconstruct: " + std::strerror(error));
    return pid;
  }

  pid_t pid_ = -1;
  Clock::time_point start_;
};

std::string formatSeconds(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", s);
  return buffer;
}

std::string describeWaitStatus(int status) {
  if (WIFSIGNALED(status)) {
    const char* name = sigabbrev_np(WTERMSIG(status));
    return std::string("killed by signal ") + (name ? std::string("SIG") + name : std::to_string(WTERMSIG(status)));
  }
  return "exit code " + std::to_string(WEXITSTATUS(status));
}

int exitCodeOf(int status) { return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status); }

// The outcome of a child that ended by itself: ok only with exit 0 and a finished model.json
// for this input.
Outcome finishedOutcome(const BatchInput& input, const fs::path& outdir, int status, double seconds) {
  Outcome o;
  o.exit_code = exitCodeOf(status);
  o.seconds = seconds;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    o.model = readFinishedModel(outdir / input.name / "model.json");
    if (o.model) {
      o.status = "ok";
      return o;
    }
    o.message = "exit code 0 but no finished model.json";
  } else {
    o.message = WIFSIGNALED(status) ? describeWaitStatus(status)
                                    : failureReason(ChildProcess::logPath(outdir, input.name));
  }
  o.status = "failed";
  removePartialFolders(outdir, input.name);
  return o;
}

std::string progressDetail(const Outcome& o) {
  if (o.status == "ok" || o.status == "skipped") {
    std::string s = std::to_string(o.model->surfaces) + " surfaces, " + std::to_string(o.model->curves) + " curves, " +
                    std::to_string(o.model->vertices) + " vertices";
    if (o.model->solid_valid) s += *o.model->solid_valid ? ", valid solid" : ", no valid solid";
    return s;
  }
  return o.message;
}

struct BatchRun {
  std::vector<Outcome> outcomes;  // one per selected input
  int stop_signal = 0;
  std::string usage_error;  // set when reconstruct rejected the options after --
  double seconds = 0;
};

class BatchRunner {
 public:
  BatchRunner(const BatchArguments& a, const fs::path& outdir, const std::vector<BatchInput>& inputs)
      : a_(a), outdir_(outdir), inputs_(inputs), live_(nvd::cli::liveLineWanted(a.quiet)) {
    run_.outcomes.resize(inputs.size());
  }

  BatchRun run() {
    const auto t0 = Clock::now();
    live_.begin(countsLabel());
    std::vector<size_t> todo;
    for (size_t i = 0; i < inputs_.size(); ++i) {
      if (skipFinished(i)) continue;
      removePartialFolders(outdir_, inputs_[i].name);
      todo.push_back(i);
    }
    size_t next = 0;
    while (true) {
      if (g_stop_signal) {
        stopAll();
        break;
      }
      while (running_.size() < size_t(a_.jobs) && next < todo.size() && run_.usage_error.empty())
        start(todo[next++]);
      if (running_.empty() && (next == todo.size() || !run_.usage_error.empty())) break;
      reapEnded();
      killTimedOut();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    live_.end();
    if (!run_.stop_signal) run_.stop_signal = g_stop_signal;  // arrived as the last child ended
    run_.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return std::move(run_);
  }

 private:
  struct Running {
    size_t input;
    ChildProcess child;
    bool timed_out = false;
  };

  bool skipFinished(size_t i) {
    auto model = readFinishedModel(outdir_ / inputs_[i].name / "model.json");
    // A result of another input under the same name (the list changed) is redone.
    if (!model || (!model->input.empty() && model->input != inputs_[i].path.string())) return false;
    Outcome& o = run_.outcomes[i];
    o.status = "skipped";
    o.model = std::move(model);
    report(i);
    return true;
  }

  // An input whose child cannot be started (its log cannot be written, no processes left) fails
  // alone; the batch goes on with the others.
  void start(size_t i) {
    try {
      running_.push_back({i, ChildProcess(inputs_[i], outdir_, a_.reconstruct_options)});
    } catch (const nvd::Error& e) {
      run_.outcomes[i].status = "failed";
      run_.outcomes[i].message = e.what();
      report(i);
    }
  }

  void reapEnded() {
    for (auto it = running_.begin(); it != running_.end();) {
      const std::optional<int> status = it->child.poll(false);
      if (!status) {
        ++it;
        continue;
      }
      if (it->timed_out) {
        Outcome& o = run_.outcomes[it->input];
        o.status = "timeout";
        o.exit_code = exitCodeOf(*status);
        o.seconds = it->child.seconds();
        o.message = "timed out after " + formatSeconds(a_.timeout) + " s";
        removePartialFolders(outdir_, inputs_[it->input].name);
      } else {
        run_.outcomes[it->input] = finishedOutcome(inputs_[it->input], outdir_, *status, it->child.seconds());
        const int code = *run_.outcomes[it->input].exit_code;
        if (WIFEXITED(*status) && code >= kFirstUsageExitCode && code <= kLastUsageExitCode && run_.usage_error.empty())
          run_.usage_error = run_.outcomes[it->input].message;
      }
      report(it->input);
      it = running_.erase(it);
    }
  }

  void killTimedOut() {
    if (a_.timeout <= 0) return;
    for (Running& r : running_)
      if (!r.timed_out && r.child.seconds() > a_.timeout) {
        r.child.kill();
        r.timed_out = true;
      }
  }

  void stopAll() {
    run_.stop_signal = g_stop_signal;
    for (Running& r : running_) r.child.kill();
    for (Running& r : running_) {
      const std::optional<int> status = r.child.poll(true);
      Outcome& o = run_.outcomes[r.input];
      o.status = "interrupted";
      if (status) o.exit_code = exitCodeOf(*status);
      o.seconds = r.child.seconds();
      o.message = std::string("batch stopped by ") + (run_.stop_signal == SIGINT ? "SIGINT" : "SIGTERM");
      removePartialFolders(outdir_, inputs_[r.input].name);
    }
    running_.clear();
  }

  void report(size_t i) {
    if (a_.quiet) return;
    ++reported_;
    const Outcome& o = run_.outcomes[i];
    std::string timing = o.seconds ? " " + formatSeconds(*o.seconds) + " s" : "";
    live_.print("nvd batch: [" + std::to_string(reported_) + "/" + std::to_string(inputs_.size()) + "] " +
                inputs_[i].name + ": " + o.status + timing + "  " + progressDetail(o));
    if (o.status == "ok" || o.status == "skipped") ++succeeded_;
    else ++failed_;
    live_.relabel(countsLabel());
  }

  // The whole batch's live line on a terminal (the clock is the batch's).
  std::string countsLabel() const {
    return "nvd batch: " + std::to_string(reported_) + "/" + std::to_string(inputs_.size()) + " done, " +
           std::to_string(succeeded_) + " ok, " + std::to_string(failed_) + " failed";
  }

  const BatchArguments& a_;
  fs::path outdir_;
  const std::vector<BatchInput>& inputs_;
  BatchRun run_;
  std::vector<Running> running_;
  size_t reported_ = 0;
  size_t succeeded_ = 0, failed_ = 0;  // ok or skipped; anything else reported
  nvd::cli::LiveLine live_;
};

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// One row's fields: index, name, input, status, exit_code, seconds, surfaces, curves, vertices,
// solid_valid, volume, message (empty where it does not apply).
std::vector<std::string> summaryFields(const BatchInput& input, const Outcome& o) {
  std::vector<std::string> f{std::to_string(input.index), input.name, input.path.string(), o.status,
                             o.exit_code ? std::to_string(*o.exit_code) : "",
                             o.seconds ? formatSeconds(*o.seconds) : ""};
  if (o.model) {
    f.push_back(std::to_string(o.model->surfaces));
    f.push_back(std::to_string(o.model->curves));
    f.push_back(std::to_string(o.model->vertices));
    f.push_back(o.model->solid_valid ? (*o.model->solid_valid ? "true" : "false") : "");
    f.push_back(o.model->volume ? nvd::numberText(*o.model->volume) : "");
  } else {
    f.insert(f.end(), 5, "");
  }
  f.push_back(o.message);
  return f;
}

const std::vector<std::string> kSummaryColumns{"index",    "name",   "input",    "status",      "exit_code", "seconds",
                                               "surfaces", "curves", "vertices", "solid_valid", "volume",    "message"};

// Written to a temporary name and renamed, so a reader never sees half a file.
void writeSummaryCsv(const fs::path& path, const std::vector<BatchInput>& inputs, const BatchRun& run) {
  const fs::path temp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    nvd::io::OutputFile out(temp.string());
    std::string header;
    for (const auto& c : kSummaryColumns) header += (header.empty() ? "" : ",") + c;
    out.text(header + "\n");
    for (size_t i = 0; i < inputs.size(); ++i) {
      std::string row;
      for (const auto& field : summaryFields(inputs[i], run.outcomes[i])) row += (row.empty() ? "" : ",") + csvField(field);
      out.text(row + "\n");
    }
    out.close();
  }
  std::error_code ec;
  fs::rename(temp, path, ec);
  if (ec) throw nvd::Error(path.string() + ": cannot be written: " + ec.message());
}

// Statuses in the order the totals line lists them.
const std::vector<std::string> kStatuses{"ok", "skipped", "failed", "timeout", "interrupted", "not run"};

std::map<std::string, int> statusCounts(const BatchRun& run) {
  std::map<std::string, int> counts;
  for (const auto& status : kStatuses) counts[status] = 0;
  for (const Outcome& o : run.outcomes) ++counts[o.status];
  return counts;
}

std::string totalsLine(const BatchRun& run, const Shard& shard, size_t list_size, const fs::path& csv) {
  const auto counts = statusCounts(run);
  std::string s = std::to_string(run.outcomes.size()) + " inputs";
  if (shard.given)
    s += " (shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) + " of " +
         std::to_string(list_size) + ")";
  std::string parts;
  for (const auto& status : kStatuses)
    if (counts.at(status) > 0 || status == "ok")
      parts += (parts.empty() ? ": " : ", ") + std::to_string(counts.at(status)) + " " + status;
  return s + parts + " in " + formatSeconds(run.seconds) + " s; summary: " + csv.string();
}

void printSummaryTable(const std::vector<BatchInput>& inputs, const BatchRun& run, const std::string& totals) {
  size_t name_width = 4;
  for (const auto& input : inputs) name_width = std::max(name_width, input.name.size());
  std::printf("%-*s  %-11s %5s %8s %8s %6s %8s %6s %10s  %s\n", int(name_width), "name", "status", "exit", "seconds",
              "surfaces", "curves", "vertices", "solid", "volume", "message");
  for (size_t i = 0; i < inputs.size(); ++i) {
    const auto f = summaryFields(inputs[i], run.outcomes[i]);
    const std::string solid = f[9].empty() ? "-" : (f[9] == "true" ? "valid" : "no");
    auto dash = [](const std::string& s) { return s.empty() ? std::string("-") : s; };
    std::printf("%-*s  %-11s %5s %8s %8s %6s %8s %6s %10s  %s\n", int(name_width), f[1].c_str(), f[3].c_str(),
                dash(f[4]).c_str(), dash(f[5]).c_str(), dash(f[6]).c_str(), dash(f[7]).c_str(), dash(f[8]).c_str(),
                solid.c_str(), dash(f[10]).c_str(), f[11].c_str());
  }
  std::printf("%s\n", totals.c_str());
}

nlohmann::json outcomeJson(const BatchInput& input, const Outcome& o) {
  nlohmann::json j{{"index", input.index}, {"name", input.name}, {"input", input.path.string()}, {"status", o.status}};
  j["exit_code"] = o.exit_code ? nlohmann::json(*o.exit_code) : nlohmann::json();
  j["seconds"] = o.seconds ? nlohmann::json(*o.seconds) : nlohmann::json();
  if (o.model) {
    j["surfaces"] = o.model->surfaces;
    j["curves"] = o.model->curves;
    j["vertices"] = o.model->vertices;
    if (o.model->solid_valid) j["solid_valid"] = *o.model->solid_valid;
    if (o.model->volume) j["volume"] = *o.model->volume;
  }
  if (!o.message.empty()) j["message"] = o.message;
  return j;
}

void printSummaryJson(const std::vector<BatchInput>& inputs, const BatchRun& run, const Shard& shard,
                      const fs::path& outdir, const fs::path& csv) {
  nlohmann::json rows = nlohmann::json::array();
  for (size_t i = 0; i < inputs.size(); ++i) rows.push_back(outcomeJson(inputs[i], run.outcomes[i]));
  nlohmann::json j{{"output", outdir.string()}, {"summary", csv.string()}, {"counts", statusCounts(run)},
                   {"seconds", run.seconds},    {"inputs", rows}};
  if (shard.given) j["shard"] = {{"index", shard.index}, {"count", shard.count}};
  std::printf("%s\n", j.dump().c_str());
}

fs::path summaryPath(const fs::path& outdir, const Shard& shard) {
  if (!shard.given) return outdir / "summary.csv";
  return outdir / ("summary-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv");
}

fs::path prepareOutputFolder(const std::string& output) {
  const fs::path outdir = fs::absolute(fs::path(output)).lexically_normal();
  std::error_code ec;
  fs::create_directories(outdir / "logs", ec);
  if (ec) throw nvd::Error(output + ": cannot create the output folder: " + ec.message());
  return outdir;
}

void run(const BatchArguments& a) {
  checkArguments(a);
  const Shard shard = parseShard(a.shard);
  std::vector<BatchInput> all = readInputList(a.list);
  assignNames(all);
  const std::vector<BatchInput> inputs = selectShard(all, shard);
  const fs::path outdir = prepareOutputFolder(a.output);
  const fs::path csv = summaryPath(outdir, shard);
  installStopHandlers();
  const BatchRun run = BatchRunner(a, outdir, inputs).run();
  writeSummaryCsv(csv, inputs, run);
  const std::string totals = totalsLine(run, shard, all.size(), csv);
  if (a.json) printSummaryJson(inputs, run, shard, outdir, csv);
  else printSummaryTable(inputs, run, totals);
  std::fflush(stdout);
  if (!run.usage_error.empty())
    throw nvd::Error("reconstruct rejected the options after --: " + run.usage_error + " (see " +
                     (outdir / "logs").string() + ")");
  if (run.stop_signal) {
    if (!a.quiet) std::fprintf(stderr, "nvd batch: stopped by a signal; %s\n", totals.c_str());
    throw CLI::RuntimeError(128 + run.stop_signal);
  }
  const auto counts = statusCounts(run);
  if (counts.at("failed") + counts.at("timeout") > 0) throw CLI::RuntimeError(kSomeInputsFailed);
}

nvd::cli::Registrar registrar([](CLI::App& app) {
  auto args = std::make_shared<BatchArguments>();
  auto* cmd = app.add_subcommand(
      "batch",
      "Reconstruct every input of a list (one path a line), each in its own process: resumable, --jobs, --shard "
      "i/n, --timeout; writes OUTDIR/<name>/, OUTDIR/logs/<name>.log and OUTDIR/summary.csv (docs/batch.md)");
  cmd->add_option("LIST", args->list,
                  "text file, one input path a line; blank lines and lines starting with # are skipped; relative "
                  "paths are relative to the list's folder")
      ->required();
  cmd->add_option("-o,--output", args->output, "output folder: <name>/ per input, logs/, summary.csv")->required();
  cmd->add_option("-j,--jobs", args->jobs, "inputs reconstructed at once")->capture_default_str();
  cmd->add_option("--shard", args->shard,
                  "i/n: only the inputs whose 0-based list index % n == i; writes summary-<i>-of-<n>.csv");
  cmd->add_option("--timeout", args->timeout, "seconds per input before it is killed and recorded as timeout; 0: none")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress lines on stderr");
  cmd->add_flag("--json", args->json, "print the summary as one JSON line instead of a table");
  cmd->add_option("RECONSTRUCT_OPTIONS", args->reconstruct_options,
                  "after --: options given to every `nvd reconstruct` (not -o), e.g. -- --resolution 128 --no-solid");
  cmd->footer(
      "Exit codes: 0 every input ok or skipped; 1 the batch could not run (bad list or options; one line on stderr); "
      "2 the batch ran but some inputs failed or timed out (see the summary); 130/143 stopped by SIGINT/SIGTERM.");
  cmd->callback([args] { run(*args); });
});

}  // namespace
