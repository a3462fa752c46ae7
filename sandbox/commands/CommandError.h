#pragma once
// An error a command reports to the user: one line on stderr, a non-zero exit status.

#include <stdexcept>
#include <string>

namespace tether::sandbox {

// Exit statuses: 1 for bad input (scene, option value, file), 2 for a command-line
// usage error, 3 for a simulation that diverged.
enum ExitStatus { exitOk = 0, exitBadInput = 1, exitUsage = 2, exitDiverged = 3 };

class CommandError : public std::runtime_error {
 public:
  explicit CommandError(const std::string& message, int exitStatus = exitBadInput)
      : std::runtime_error(message), exitStatus_(exitStatus) {}
  int exitStatus() const { return exitStatus_; }

 private:
  int exitStatus_;
};

// A command-line usage error (exit status 2): a bad option, a value out of range.
[[noreturn]] inline void usage(const std::string& message) { throw CommandError(message, exitUsage); }

// "reason" for the current errno, for file errors.
std::string systemErrorText();

}  // namespace tether::sandbox
