#include "sandbox/commands/ListCommand.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "physics/scene/SceneLoader.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/SceneCatalog.h"
#include "sandbox/commands/SceneImages.h"

namespace tether::sandbox {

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
      auto plural = [](size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
      std::ostringstream size;
      size << scene.info.dimension << "D, " << plural(bodies, "body", "bodies") << ", "
           << plural(constraints, "constraint", "constraints");
      std::cout << std::setw(33) << size.str() << ' '
                << (scene.info.description.empty() ? scene.info.name : scene.info.description) << '\n';
    } catch (const SceneError& e) {
      std::cout << "(invalid: " << e.what() << ")\n";
    }
  }
  return exitOk;
}

}  // namespace tether::sandbox
