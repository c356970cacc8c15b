#pragma once
// An output folder that is either absent, the older complete result or the new complete one,
// never half written: it is written under a temporary name beside OUTDIR (OUTDIR.partial-PID)
// and swapped into place when complete. Stop signals are deferred while it is written
// (io/stop_signals.h), and a stop removes the temporary folder before the signal takes effect.
// `nvd reconstruct` writes its folder this way, and `nvd batch` cleans up after a child that
// was killed before it could.
#include <filesystem>
#include <string>

#include "io/stop_signals.h"

namespace nvd::io {

class AtomicOutputFolder {
 public:
  // Creates OUTDIR's parent and the empty temporary folder, and removes the temporary folders
  // that runs which no longer exist left beside OUTDIR.
  explicit AtomicOutputFolder(const std::string& dir);
  // Not committed (an error, a stop): the temporary folder is removed, OUTDIR untouched.
  ~AtomicOutputFolder();
  AtomicOutputFolder(const AtomicOutputFolder&) = delete;
  AtomicOutputFolder& operator=(const AtomicOutputFolder&) = delete;

  // Where the files go until commit().
  const std::filesystem::path& temporary() const { return temp_; }
  // Between two files: when a stop signal came, removes the temporary folder, delivers the
  // signal as the caller had it, and (if that did not end the process) throws.
  void checkpoint();
  // Puts the finished temporary folder at OUTDIR.
  void commit();

 private:
  std::string dir_;  // as the caller named it, for messages
  std::filesystem::path final_path_, temp_;
  bool committed_ = false;
  DeferStopSignals stop_signals_;
};

// Every temporary folder of OUTDIR (parent/name.partial-*), for a caller that knows its writer
// has ended (a batch's child that was killed or failed).
void removePartialFolders(const std::filesystem::path& parent, const std::string& name);

}  // namespace nvd::io
