#pragma once
// OpenCASCADE's translators (STEP/IGES readers and writers) print progress and warnings on
// stdout through the default messenger; nvd's output must stay its own. Header-only: only
// the modules that link OpenCASCADE (cad/, fit/) include it.
#include <Message.hxx>
#include <Message_Messenger.hxx>

namespace nvd::io {

inline void silenceOpenCascadeMessages() {
  static const bool done = [] {
    Message::DefaultMessenger()->ChangePrinters().Clear();
    return true;
  }();
  (void)done;
}

}  // namespace nvd::io
