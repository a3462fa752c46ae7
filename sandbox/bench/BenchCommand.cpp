#include "sandbox/bench/BenchCommand.h"

#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "physics/scene/SceneLoader.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/output/TraceWriter.h"
#include "sandbox/bench/BenchReport.h"
#include "sandbox/bench/BenchSimulation.h"
#include "sandbox/bench/PlotScript.h"
#include "sandbox/commands/Progress.h"
#include "sandbox/commands/Interruption.h"

extern char** environ;

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// --- the machine ----------------------------------------------------------------------

std::string cpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown CPU";
}

// One core for the whole bench (the last one this process may use), so that the
// timings do not wander between cores. As `taskset -c N` would, from inside.
std::string pinToOneCore() {
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return "not pinned (" + systemErrorText() + ")";
  int core = -1;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (CPU_ISSET(c, &allowed)) core = c;
  }
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(core, &one);
  if (core < 0 || sched_setaffinity(0, sizeof one, &one) != 0) return "not pinned (" + systemErrorText() + ")";
  return "pinned to CPU " + std::to_string(core) + " of " + std::to_string(CPU_COUNT(&allowed));
}

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

// Runs a program (no shell), its output on ours or discarded; returns its exit status
// (-1: it could not be started).
int runProgram(const std::vector<std::string>& arguments, bool quiet) {
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (quiet) {
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  }
  pid_t pid;
  const int started = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// A Python 3 with matplotlib: Debian's (python3-matplotlib) first, then the one on PATH.
std::string pythonWithMatplotlib() {
  for (const char* candidate : {"/usr/bin/python3", "python3"}) {
    if (runProgram({candidate, "-c", "import matplotlib"}, true) == 0) return candidate;
  }
  return "";
}

// --- choosing what runs -------------------------------------------------------------------

// The items named in a --scenes or --solvers list, in its order; an unknown name is a
// usage error that lists the known ones.
template <typename Item>
std::vector<Item> chosenByName(const std::vector<Item>& all, const std::string& list, const std::string& option,
                               const std::string& what) {
  std::vector<Item> chosen;
  for (const std::string& id : parseNameList(list, option)) {
    const auto found = std::find_if(all.begin(), all.end(), [&](const Item& item) { return item.id == id; });
    if (found == all.end()) {
      std::string names;
      for (const Item& item : all) names += (names.empty() ? "" : ", ") + item.id;
      throw CommandError(option + ": unknown " + what + " '" + id + "' (known: " + names + ")", exitUsage);
    }
    chosen.push_back(*found);
  }
  return chosen;
}

std::vector<BenchCase> chosenCases(const BenchOptions& options) {
  std::vector<BenchCase> all = benchCases();
  if (!options.scenes.empty()) return chosenByName(all, options.scenes, "--scenes", "bench scene");
  if (!options.quick) return all;
  std::vector<BenchCase> quick;
  for (BenchCase& c : all) {
    if (c.quick) quick.push_back(std::move(c));
  }
  return quick;
}

std::vector<Contender> chosenContenders(const BenchOptions& options) {
  const std::vector<Contender> all = allContenders();
  return options.solvers.empty() ? all : chosenByName(all, options.solvers, "--solvers", "solver or peer");
}

void listCases(const std::vector<Contender>& contenders) {
  for (const BenchCase& c : benchCases()) {
    std::cout << c.id << std::string(c.id.size() < 28 ? 28 - c.id.size() : 1, ' ') << c.title << " (" << c.reference
              << ")" << (c.quick ? ", in --quick" : "") << '\n';
  }
  std::cout << "\nsolvers and peers:";
  for (const Contender& c : contenders) {
    std::cout << ' ' << c.id << (contenderBuilt(c) ? "" : " (not built: install " + missingPackage(c) + ")");
  }
  std::cout << '\n';
}

// --- the scaling runs ---------------------------------------------------------------------

ScalingResult timeChain(const Contender& contender, int links, bool quick, const BenchLimits& limits) {
  const Effort effort = everydayEffort(contender);
  ScalingResult result;
  result.contender = contender.id;
  result.engine = contender.engine;
  result.effortLabel = effortLabel(contender, effort);
  result.links = links;
  constexpr int warmUp = 5;
  const int timed = quick ? 10 : 20;
  if (estimatedWork(contender, effort, warmUp + timed, 2 * links) > limits.workBudget) {
    result.status = "over_budget";
    return result;
  }
  const std::string text = pinnedChainScene(links, 1.0 / 60.0, 1.0).dump();
  std::vector<double> perStep;
  try {
    for (int repeat = 0; repeat < std::max(1, quick ? 1 : limits.repeats); ++repeat) {
      Scene scene = loadScene(text, "chain of " + std::to_string(links));
      auto simulation = makeSimulation<2>(contender, effort, std::move(std::get<World<2>>(scene.world)));
      for (int i = 0; i < warmUp; ++i) simulation->step();
      const auto start = Clock::now();
      for (int i = 0; i < timed; ++i) simulation->step();
      perStep.push_back(std::chrono::duration<double>(Clock::now() - start).count() / timed);
    }
  } catch (const Unsupported& e) {
    result.status = contenderBuilt(contender) ? "unsupported" : "not_built";
    result.note = e.what();
    return result;
  }
  std::sort(perStep.begin(), perStep.end());
  result.steps = timed;
  result.usPerStep = 1e6 * perStep[perStep.size() / 2];
  return result;
}

void writeFile(const fs::path& path, const std::string& what, const std::string& text) {
  OutputFile file(path.string(), what);
  file.stream() << text;
  file.commit();
}

}  // namespace

int benchCommand(const BenchOptions& options, const std::string& commandLine) {
  const std::vector<Contender> contenders = chosenContenders(options);
  if (options.list) {
    listCases(contenders);
    return exitOk;
  }
  const std::vector<BenchCase> cases = chosenCases(options);
  BenchLimits limits;
  limits.repeats = options.quick ? 1 : options.repeats;

  const fs::path folder(options.out);
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw CommandError("--out: '" + options.out + "' exists and is not a folder");
  }
  fs::create_directories(folder / "scenes", ec);
  if (ec) throw CommandError("--out: cannot create the folder '" + options.out + "': " + ec.message());
  // Outputs are written whole at the end; opening them now fails early on a bad folder.
  OutputFile csv((folder / "bench.csv").string(), "bench CSV");
  OutputFile scalingCsv((folder / "scaling.csv").string(), "scaling CSV");
  OutputFile summary((folder / "summary.md").string(), "bench summary");

  BenchMachine machine{cpuModel(), std::string("g++ ") + __VERSION__, TETHER_BUILD_TYPE, pinToOneCore(), commandLine,
                       today(), {}};
  if (std::string(TETHER_BUILD_TYPE) != "Release") {
    std::cerr << "sandbox bench: warning: this is a " << TETHER_BUILD_TYPE
              << " build; timings mean something in a Release build only\n";
  }
  std::set<std::string> reported;
  for (const Contender& c : contenders) {
    if (!c.peer || !reported.insert(c.engine).second) continue;
    machine.peers.push_back(c.engine + (contenderBuilt(c) ? ": built" : ": not built (install " + missingPackage(c) + ")"));
    if (!contenderBuilt(c)) {
      std::cerr << "sandbox bench: " << c.engine << " is not built in (install " << missingPackage(c)
                << ", then configure and build again); running without it\n";
    }
  }

  // The scene files, as they run: DIR/scenes/ID.json.
  std::vector<std::string> sceneTexts, scenePaths;
  for (const BenchCase& c : cases) {
    const fs::path path = folder / "scenes" / (c.id + ".json");
    sceneTexts.push_back(c.scene.dump(1));
    scenePaths.push_back(path.string());
    writeFile(path, "bench scene", sceneTexts.back() + "\n");
  }

  // The plan, then the runs.
  struct Planned {
    size_t caseIndex;
    const Contender* contender;
    Effort effort;
  };
  std::vector<Planned> plan;
  for (size_t i = 0; i < cases.size(); ++i) {
    for (const Contender& c : contenders) {
      for (const Effort& e : effortSweep(c, options.quick || cases[i].shortSweep)) plan.push_back({i, &c, e});
    }
  }
  const std::vector<int> sizes = options.quick ? std::vector<int>{100, 1000, 10000} : std::vector<int>{100, 1000, 10000, 100000};
  const bool scaling = options.scaling == "on";
  Progress progress("bench", long(plan.size() + (scaling ? sizes.size() * contenders.size() : 0)));
  std::vector<BenchResult> results;
  std::set<std::pair<size_t, std::string>> cannot;  // (case, contender) that cannot run
  size_t done = 0;
  for (const Planned& p : plan) {
    const BenchCase& c = cases[p.caseIndex];
    progress.show(long(done++), c.id + " " + p.contender->id + " " + effortLabel(*p.contender, p.effort));
    throwIfInterrupted();
    if (cannot.count({p.caseIndex, p.contender->id})) continue;
    BenchResult result = runBenchmark(c, sceneTexts[p.caseIndex], scenePaths[p.caseIndex], *p.contender, p.effort, limits);
    if (result.status == "unsupported" || result.status == "not_built") {
      cannot.insert({p.caseIndex, p.contender->id});
      result.effortLabel = "";
    }
    results.push_back(std::move(result));
  }
  std::vector<ScalingResult> scalingResults;
  if (scaling) {
    for (const Contender& c : contenders) {
      for (int links : sizes) {
        progress.show(long(done++), "scaling " + c.id + " " + std::to_string(links) + " links");
        scalingResults.push_back(timeChain(c, links, options.quick, limits));
        if (scalingResults.back().status == "unsupported" || scalingResults.back().status == "not_built") break;
      }
    }
  }
  progress.show(long(done), "done");

  writeBenchCsv(csv.stream(), cases, results);
  writeScalingCsv(scalingCsv.stream(), scalingResults);
  writeSummary(summary.stream(), machine, cases, results, scalingResults);
  for (OutputFile* file : {&csv, &scalingCsv, &summary}) file->prepare();  // all written, or none named
  csv.commit();
  scalingCsv.commit();
  summary.commit();
  std::cout << "bench: " << results.size() << " lines written to " << csv.path() << " and " << scalingCsv.path()
            << ", summary in " << summary.path() << '\n';

  const fs::path script = folder / "plot_bench.py";
  writeFile(script, "plot script", plotScriptSource());
  const std::string python = pythonWithMatplotlib();
  if (python.empty()) {
    std::cerr << "sandbox bench: no plots: matplotlib is not installed (Debian: python3-matplotlib); the CSV files "
                 "and the summary are written, and `python3 "
              << script.string() << ' ' << folder.string() << "` draws them later\n";
    return exitOk;
  }
  if (runProgram({python, script.string(), folder.string()}, true) != 0) {
    throw CommandError("bench: the plot script failed: run `" + python + " " + script.string() + " " + folder.string() +
                       "` to see why");
  }
  std::cout << "  plots written to " << (folder / "plots").string() << "/\n";
  return exitOk;
}

}  // namespace tether::sandbox
