#include "sandbox/commands/Interruption.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

#include "sandbox/commands/CommandError.h"

namespace tether::sandbox {

namespace {

constexpr int exitInterrupted = 130;
constexpr size_t registrySize = 64;

std::atomic<int> pendingSignal{0};
// Paths the handler may unlink: C strings owned by the registration, or null.
std::array<std::atomic<char*>, registrySize> registry{};

const char* signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
  }
  return "a signal";
}

extern "C" void onSignal(int signal) {
  if (pendingSignal.exchange(signal) == 0) return;  // the command stops at its next check
  for (auto& slot : registry) {
    if (char* path = slot.load()) ::unlink(path);
  }
  ::_exit(exitInterrupted);
}

}  // namespace

void installInterruptionHandlers() {
  struct sigaction action {};
  action.sa_handler = onSignal;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  ::signal(SIGXFSZ, SIG_IGN);
}

void throwIfInterrupted() {
  if (const int signal = pendingSignal.load()) {
    throw CommandError(std::string("interrupted by ") + signalName(signal) + "; no output written", exitInterrupted);
  }
}

EmergencyCleanup::EmergencyCleanup(const std::string& path) {
  char* copy = ::strdup(path.c_str());
  for (size_t i = 0; i < registrySize; ++i) {
    char* expected = nullptr;
    if (registry[i].compare_exchange_strong(expected, copy)) {
      slot_ = int(i);
      return;
    }
  }
  std::free(copy);  // full: this file is removed by the unwinding, not by a second signal
}

EmergencyCleanup::~EmergencyCleanup() {
  if (slot_ >= 0) std::free(registry[size_t(slot_)].exchange(nullptr));
}

}  // namespace tether::sandbox
