// sandbox: Tether's command-line program. See INTERFACE.md for the contract.
//
//   sandbox list                  built-in scenes
//   sandbox run SCENE [options]   simulate headless; state, metrics, frames, video
//   sandbox snapshot SCENE --out F.png   one frame, rendered off-screen
//   sandbox view SCENE            a window with panels
//   sandbox bench                 speed against error: CSV, plots and a summary

#include <CLI/CLI.hpp>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "physics/scene/SceneLoader.h"
#include "sandbox/CommandError.h"
#include "sandbox/RunCommand.h"
#include "sandbox/SceneCatalog.h"
#include "sandbox/SceneImages.h"
#include "sandbox/SnapshotCommand.h"
#include "sandbox/ViewCommand.h"
#include "sandbox/bench/BenchCommand.h"

namespace {

using namespace tether;
using namespace tether::sandbox;

// One line per built-in scene: id, dimension and size, then its description, in
// aligned columns.
int listCommand() {
  const auto ids = builtinSceneIds();
  if (ids.empty()) throw CommandError("no built-in scenes in '" + assetDirectory() + "/scenes'");
  size_t idWidth = 0;
  for (const std::string& id : ids) idWidth = std::max(idWidth, id.size());
  for (const std::string& id : ids) {
    const std::string path = resolveScenePath(id);
    std::cout << std::left << std::setw(int(idWidth) + 2) << id;
    try {
      const Scene scene = loadScene(readTextFile(path), path, imagesBesideScene(path));
      const auto [bodies, constraints] = std::visit(
          [](const auto& world) {
            // The scene's own bodies: not a controller's helpers (the ninja rope's pivot).
            const auto bodies = std::count_if(world.bodies().begin(), world.bodies().end(),
                                              [](const auto& body) { return !body.helper; });
            return std::make_pair(size_t(bodies), world.constraints().size());
          },
          scene.world);
      std::ostringstream size;
      size << scene.info.dimension << "D, " << bodies << " bodies, " << constraints << " constraints";
      std::cout << std::setw(33) << size.str() << ' '
                << (scene.info.description.empty() ? scene.info.name : scene.info.description) << '\n';
    } catch (const SceneError& e) {
      std::cout << "(invalid: " << e.what() << ")\n";
    }
  }
  return exitOk;
}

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


}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tether: a sandbox for watching constraint solvers work", "sandbox"};
  app.require_subcommand(0, 1);
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("sandbox: ") + e.what() + " (see `sandbox --help`)\n";
  });

  app.add_subcommand("list", "List the built-in scenes");

  RunOptions run;
  addRunCommand(app, run);
  SnapshotOptions snapshot;
  addSnapshotCommand(app, snapshot);

  ViewOptions view;
  addViewCommand(app, view);
  BenchOptions bench;
  addBenchCommand(app, bench);
  // Set after the subcommands so they do not inherit it: an unknown command is reported
  // below by name, an unknown option of `run` is an error.
  app.allow_extras();

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return exitUsage;
  }

  if (app.get_subcommands().empty()) {
    const auto extras = app.remaining();
    if (extras.empty()) {
      std::cerr << app.help();
    } else {
      std::cerr << "sandbox: unknown command '" << extras.front()
                << "' (commands: list, run, view, snapshot, bench; see `sandbox --help`)\n";
    }
    return exitUsage;
  }

  try {
    if (app.got_subcommand("list")) return listCommand();
    if (app.got_subcommand("run")) return runCommand(run);
    if (app.got_subcommand("view")) return viewCommand(view);
    if (app.got_subcommand("snapshot")) return snapshotCommand(snapshot);
    if (app.got_subcommand("bench")) {
      std::string commandLine = "sandbox";
      for (int i = 1; i < argc; ++i) commandLine += std::string(" ") + argv[i];
      return benchCommand(bench, commandLine);
    }
  } catch (const CommandError& e) {
    std::cerr << "sandbox: error: " << oneLine(e.what()) << '\n';
    return e.exitStatus();
  } catch (const std::exception& e) {
    std::cerr << "sandbox: internal error: " << oneLine(e.what()) << '\n';
    return exitBadInput;
  }
  return exitOk;
}
