#include "io/atomic_output_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace nvd::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPartialTag = ".partial-";
constexpr const char* kPartialOldTag = ".partial-old-";

// "-o out/" names the folder out: without this its filename is empty, the temporary folder
// lands inside the old output and the swap cannot work.
fs::path namedFolder(const std::string& dir) {
  fs::path path = fs::path(dir).lexically_normal();
  while (!path.has_filename() && path.has_parent_path() && path.parent_path() != path) path = path.parent_path();
  return path;
}

fs::path parentOf(const fs::path& folder) { return folder.has_parent_path() ? folder.parent_path() : fs::path("."); }

fs::path besideWithTag(const fs::path& folder, const char* tag) {
  return parentOf(folder) / (folder.filename().string() + tag + std::to_string(::getpid()));
}

// Temporary folders beside OUTDIR (OUTDIR.partial-PID, OUTDIR.partial-old-PID) of runs that no
// longer exist (SIGKILL, a crash, power loss): removed, so they do not pile up. Only folders
// with exactly these names (the writer's own) are touched; a live process's is left alone (two
// runs may write the same OUTDIR; the last rename wins). Best effort: a failure here must not
// cost the new result.
void removeStaleTemporaries(const fs::path& parent, const std::string& name) {
  try {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(parent, ec)) {
      const std::string f = entry.path().filename().string();
      for (const std::string tag : {kPartialTag, kPartialOldTag}) {
        const std::string prefix = name + tag;
        if (f.size() <= prefix.size() || f.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = f.substr(prefix.size());
        if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
        if (!entry.is_directory(ec) || entry.is_symlink(ec)) continue;
        const pid_t pid = pid_t(std::stol(digits));
        if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) fs::remove_all(entry.path(), ec);
      }
    }
  } catch (const fs::filesystem_error&) {
  }
}

// Puts the finished `temp` at `final_path`. With an older folder there, the two are swapped
// in one step (renameat2 RENAME_EXCHANGE), so at every instant OUTDIR is either the old
// complete result or the new one, even under SIGKILL; the old one, now under the temporary
// name, is then removed. Filesystems without the exchange get old -> OUTDIR.partial-old-PID,
// temp -> OUTDIR: a moment without OUTDIR, but never a half-written one.
void moveIntoPlace(const fs::path& temp, const fs::path& final_path) {
  std::error_code ec;
  const bool old_exists = fs::exists(fs::symlink_status(final_path, ec));
  if (old_exists) {
#ifdef RENAME_EXCHANGE
    if (::renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, final_path.c_str(), RENAME_EXCHANGE) == 0) {
      fs::remove_all(temp, ec);
      return;
    }
    if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP)
      throw Error(final_path.string() + ": cannot move the finished output into place: " + std::strerror(errno));
#endif
    const fs::path old = besideWithTag(final_path, kPartialOldTag);
    fs::remove_all(old, ec);
    fs::rename(final_path, old, ec);
    if (ec) throw Error(final_path.string() + ": cannot replace the old output folder: " + ec.message());
    fs::rename(temp, final_path, ec);
    if (ec) {
      std::error_code back;
      fs::rename(old, final_path, back);  // keep the older result rather than none
      throw Error(final_path.string() + ": cannot move the finished output into place: " + ec.message());
    }
    fs::remove_all(old, ec);
    return;
  }
  fs::rename(temp, final_path, ec);
  if (ec) throw Error(final_path.string() + ": cannot move the finished output into place: " + ec.message());
}

}  // namespace

AtomicOutputFolder::AtomicOutputFolder(const std::string& dir)
    : dir_(dir), final_path_(namedFolder(dir)), temp_(besideWithTag(final_path_, kPartialTag)) {
  const fs::path parent = parentOf(final_path_);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw Error(parent.string() + ": cannot create the output folder's parent: " + ec.message());
  fs::remove_all(temp_, ec);
  removeStaleTemporaries(parent, final_path_.filename().string());
  fs::create_directories(temp_, ec);
  if (ec) {
    fs::remove_all(temp_, ec);
    throw Error(temp_.string() + ": cannot create: " + ec.message());
  }
}

AtomicOutputFolder::~AtomicOutputFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void AtomicOutputFolder::checkpoint() {
  const int signal_number = caughtStopSignal();
  if (!signal_number) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
  stop_signals_.deliverCaught();
  throw Error(dir_ + ": interrupted by signal " + std::to_string(signal_number) +
              " while writing; the older output (if any) is untouched");
}

void AtomicOutputFolder::commit() {
  moveIntoPlace(temp_, final_path_);
  committed_ = true;
}

void removePartialFolders(const fs::path& parent, const std::string& name) {
  std::error_code ec;
  const std::string prefix = name + kPartialTag;
  for (const auto& entry : fs::directory_iterator(parent, ec))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(entry.path(), ec);
}

}  // namespace nvd::io
