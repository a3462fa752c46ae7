#pragma once
// The command line, read once: every option of every command declared here, parsed and
// checked into the typed plan the command then carries out (RunPlan, SnapshotPlan,
// ViewPlan, BenchOptions). A mistake is reported here, before any scene is loaded, as one
// line and the usage exit status 2: an unknown option (with "did you mean"), a value out
// of range, an option that means nothing without another (--size without --frames or
// --video), an argument nobody asked for.

#include <string>
#include <variant>

#include "sandbox/commands/RunCommand.h"
#include "sandbox/commands/SnapshotCommand.h"
#include "sandbox/commands/ViewCommand.h"
#include "sandbox/bench/BenchCommand.h"

namespace tether::sandbox {

struct ListPlan {};
// Help or a usage message was printed (by CLI11): exit with this status.
struct Finished {
  int status = 0;
};

using CommandPlan = std::variant<Finished, ListPlan, RunPlan, SnapshotPlan, ViewPlan, BenchOptions>;

// Throws CommandError (status 2) for a mistake on the command line.
CommandPlan parseCommandLine(int argc, const char* const* argv);

// "sandbox run pendulum --steps 10": the command line as given, for reports.
std::string commandLineText(int argc, const char* const* argv);

}  // namespace tether::sandbox
