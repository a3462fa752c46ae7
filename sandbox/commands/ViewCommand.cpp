#include "sandbox/commands/ViewCommand.h"

#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/ViewSession.h"
#include "sandbox/output/OutputFile.h"
#include "sandbox/render/RenderError.h"
#include "sandbox/window/ScriptedInput.h"
#include "sandbox/window/Window.h"

namespace tether::sandbox {

int viewCommand(const ViewPlan& o) {
  const FrameSettings& size = o.look;
  // Bad input is reported before a window opens; the screenshot path is checked too.
  {
    const Scene scene = loadSceneWithOptions(o.scene, o.simulation);
    std::visit([&](const auto& world) { highlightedConstraint(o.look, world); }, scene.world);
  }
  if (!o.screenshot.empty()) OutputFile probe(o.screenshot, "screenshot");
  if (!o.input.empty()) window::ScriptedInput::fromFile(o.input);  // a bad script fails before the window opens
  if (!window::displayAvailable()) {
    throw CommandError("no display: `sandbox view` needs a window (set DISPLAY, or run under `xvfb-run -a`); "
                       "without one use `sandbox snapshot SCENE --out F.png` or `sandbox run SCENE --frames DIR`");
  }
  try {
    window::Window window("Tether: " + o.scene, size.width, size.height, o.uiScale);
    ViewSession session(o, window);
    session.run();
  } catch (const render::RenderError& e) {
    throw CommandError(std::string("the window could not be opened: ") + e.what() +
                       "; use `sandbox snapshot` or `sandbox run --frames` instead");
  }
  return exitOk;
}

}  // namespace tether::sandbox
