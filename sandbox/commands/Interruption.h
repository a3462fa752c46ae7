#pragma once
// SIGINT, SIGTERM and SIGHUP during a command. The first asks the command to stop: it is
// noticed between steps (throwIfInterrupted), the command unwinds, every output it had
// started is removed (no half-written file), and the program exits with status 130. A
// second signal does not wait: the temporary files registered here are removed at once
// and the program exits 130.

#include <string>

namespace tether::sandbox {

// Once, at the start of main(). Also ignores SIGPIPE and SIGXFSZ, so that a pipe that
// closes or a file-size limit shows as a failed write with a message, not a silent death.
void installInterruptionHandlers();

// Throws CommandError (status 130) when a signal asked the command to stop.
void throwIfInterrupted();

// A temporary file that the second signal removes; unregistered when it goes out of
// scope. The registry has a fixed number of places (the handler may not allocate).
class EmergencyCleanup {
 public:
  explicit EmergencyCleanup(const std::string& path);
  EmergencyCleanup(const EmergencyCleanup&) = delete;
  EmergencyCleanup& operator=(const EmergencyCleanup&) = delete;
  ~EmergencyCleanup();

 private:
  int slot_ = -1;
};

}  // namespace tether::sandbox
