// sandbox: Tether's command-line program. See the README for the whole interface.
//
//   sandbox list                  built-in scenes
//   sandbox run SCENE [options]   simulate headless; state, metrics, frames, video
//   sandbox snapshot SCENE --out F.png   one frame, rendered off-screen
//   sandbox view SCENE            a window with panels
//   sandbox bench                 speed against error: CSV, plots and a summary
//
// The command line is read and checked once (CommandLine.cpp) into the plan of one
// command, which is then carried out.

#include <iostream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/CommandLine.h"
#include "sandbox/commands/Interruption.h"
#include "sandbox/commands/ListCommand.h"

namespace {

using namespace tether::sandbox;

// Error messages stay on one line even when they quote a name with a line break in it.
std::string oneLine(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '\n') escaped += "\\n";
    else if (c == '\r') escaped += "\\r";
    else escaped += c;
  }
  return escaped;
}

struct Execute {
  std::string commandLine;
  int operator()(const Finished& finished) const { return finished.status; }
  int operator()(const ListPlan&) const { return listCommand(); }
  int operator()(const RunPlan& plan) const { return runCommand(plan); }
  int operator()(const SnapshotPlan& plan) const { return snapshotCommand(plan); }
  int operator()(const ViewPlan& plan) const { return viewCommand(plan); }
  int operator()(const BenchOptions& plan) const { return benchCommand(plan, commandLine); }
};

}  // namespace

int main(int argc, char** argv) {
  installInterruptionHandlers();
  try {
    const CommandPlan plan = parseCommandLine(argc, argv);
    return std::visit(Execute{commandLineText(argc, argv)}, plan);
  } catch (const CommandError& e) {
    std::cerr << "sandbox: error: " << oneLine(e.what()) << '\n';
    return e.exitStatus();
  } catch (const std::exception& e) {
    std::cerr << "sandbox: internal error: " << oneLine(e.what()) << '\n';
    return exitBadInput;
  }
}
