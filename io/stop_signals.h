#pragma once
// SIGINT / SIGTERM (and SIGHUP while a folder is written) turned into a flag that a long job
// looks at between its steps, so it stops where it can clean up instead of dying in the middle
// of a step and leaving half a result behind. Both ways below share one handler and one flag.
namespace nvd::io {

// The stop signal the handler caught (0: none).
int caughtStopSignal();

// For a process that watches caughtStopSignal() until it ends (`nvd batch`): from now on
// SIGINT and SIGTERM only set the flag. Without SA_RESTART, so a blocking call they interrupt
// returns at once and the watcher reacts.
void catchStopSignals();

// For the length of one job (a folder being written): SIGINT, SIGTERM and SIGHUP only set the
// flag; at the end the previous dispositions come back and a signal that came meanwhile is
// raised again, so the process ends as the signal says, or a caller with its own handler
// (Python) sees it. A signal that was being ignored (nohup, a background job) stays ignored.
// Jobs in several threads share one set of handlers: the first installs them, the last puts
// the previous ones back.
class DeferStopSignals {
 public:
  DeferStopSignals();
  ~DeferStopSignals();
  DeferStopSignals(const DeferStopSignals&) = delete;
  DeferStopSignals& operator=(const DeferStopSignals&) = delete;

  // When a stop signal came: puts the previous dispositions back and raises it (a caller
  // whose handler does not end the process gets control back).
  void deliverCaught();
};

}  // namespace nvd::io
