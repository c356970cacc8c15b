#include "io/stop_signals.h"

#include <signal.h>

#include <csignal>
#include <mutex>

namespace nvd::io {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void rememberStopSignal(int signal_number) { g_stop_signal = signal_number; }

struct sigaction catchingAction(int flags) {
  struct sigaction action {};
  action.sa_handler = rememberStopSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = flags;
  return action;
}

constexpr int kDeferredSignals[] = {SIGINT, SIGTERM, SIGHUP};
constexpr size_t kDeferredCount = sizeof kDeferredSignals / sizeof kDeferredSignals[0];

struct DeferralState {
  int depth = 0;
  struct sigaction previous[kDeferredCount] {};
  bool installed[kDeferredCount] = {};
};

// The handler itself never takes this mutex.
std::mutex& deferralMutex() {
  static std::mutex m;
  return m;
}

DeferralState& deferralState() {
  static DeferralState s;
  return s;
}

void restoreDeferredSignals() {  // with the mutex held
  DeferralState& st = deferralState();
  for (size_t i = 0; i < kDeferredCount; ++i)
    if (st.installed[i]) sigaction(kDeferredSignals[i], &st.previous[i], nullptr), st.installed[i] = false;
}

}  // namespace

int caughtStopSignal() { return g_stop_signal; }

void catchStopSignals() {
  const struct sigaction action = catchingAction(0);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

DeferStopSignals::DeferStopSignals() {
  std::lock_guard<std::mutex> lock(deferralMutex());
  DeferralState& st = deferralState();
  if (st.depth++ > 0) return;
  g_stop_signal = 0;
  // SA_RESTART: file writes in progress carry on rather than fail with EINTR.
  const struct sigaction action = catchingAction(SA_RESTART);
  for (size_t i = 0; i < kDeferredCount; ++i)
    st.installed[i] = sigaction(kDeferredSignals[i], nullptr, &st.previous[i]) == 0 &&
                      st.previous[i].sa_handler != SIG_IGN && sigaction(kDeferredSignals[i], &action, nullptr) == 0;
}

DeferStopSignals::~DeferStopSignals() {
  int pending = 0;
  {
    std::lock_guard<std::mutex> lock(deferralMutex());
    if (--deferralState().depth > 0) return;
    restoreDeferredSignals();
    pending = g_stop_signal;
    g_stop_signal = 0;
  }
  if (pending) std::raise(pending);  // one that came after the job's last look
}

void DeferStopSignals::deliverCaught() {
  const int signal_number = g_stop_signal;
  if (!signal_number) return;
  {
    std::lock_guard<std::mutex> lock(deferralMutex());
    restoreDeferredSignals();
    g_stop_signal = 0;
  }
  std::raise(signal_number);
}

}  // namespace nvd::io
