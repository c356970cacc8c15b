#include "cli/progress_display.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace nvd::cli {

namespace {

// Shorter work shows no live line at all: it would only flicker. NVD_PROGRESS_SHOW_AFTER_MS
// overrides it, so tests of the live line do not depend on how fast a stage runs.
std::chrono::milliseconds showAfter() {
  const char* env = std::getenv("NVD_PROGRESS_SHOW_AFTER_MS");
  if (env && *env) {
    char* end = nullptr;
    const long ms = std::strtol(env, &end, 10);
    if (end && *end == '\0' && ms >= 0) return std::chrono::milliseconds(ms);
  }
  return std::chrono::milliseconds(1000);
}
// A few redraws a second: enough to look alive, little enough to cost nothing.
constexpr std::chrono::milliseconds kRedraw(200);

}  // namespace

bool liveLineWanted(bool quiet) {
  if (quiet || !isatty(STDERR_FILENO)) return false;
  const char* term = std::getenv("TERM");
  return !(term && std::strcmp(term, "dumb") == 0);
}

LiveLine::LiveLine(bool live) : live_(live) {
  if (live_) thread_ = std::thread([this] { run(); });
}

LiveLine::~LiveLine() {
  if (!live_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    clearLocked();
  }
  wake_.notify_all();
  thread_.join();
}

void LiveLine::begin(const std::string& label) {
  if (!live_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  label_ = label;
  started_ = Clock::now();
  active_ = true;
}

void LiveLine::relabel(const std::string& label) {
  if (!live_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  label_ = label;
}

void LiveLine::end() {
  if (!live_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  active_ = false;
  clearLocked();
}

void LiveLine::print(const std::string& line) {
  std::unique_lock<std::mutex> lock(mutex_, std::defer_lock);
  if (live_) lock.lock();
  clearLocked();
  std::fprintf(stderr, "%s\n", line.c_str());
  // The live line comes back on the next tick.
}

void LiveLine::clearLocked() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);  // carriage return, erase to the end of the line
  std::fflush(stderr);
  drawn_ = false;
}

void LiveLine::run() {
  static const char kSpinner[] = {'|', '/', '-', '\\'};
  unsigned tick = 0;
  const std::chrono::milliseconds show_after = showAfter();
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, kRedraw);
    if (stopping_ || !active_) continue;
    const auto elapsed = Clock::now() - started_;
    if (elapsed < show_after) continue;
    // One write per redraw, erasing what is left of a longer previous line.
    std::fprintf(stderr, "\r%s %6.1f s  %c\033[K", label_.c_str(), std::chrono::duration<double>(elapsed).count(),
                 kSpinner[tick++ % 4]);
    std::fflush(stderr);
    drawn_ = true;
  }
}

}  // namespace nvd::cli
