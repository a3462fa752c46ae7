#include "sandbox/window/ScriptedInput.h"

#include <nlohmann/json.hpp>

#include <algorithm>

#include "physics/scene/JsonFields.h"
#include "physics/scene/JsonPrescan.h"
#include "sandbox/commands/CommandError.h"
#include "sandbox/commands/SceneCatalog.h"

namespace tether::window {

namespace {

const std::vector<std::string> pressKeys = {"space", "s", "r", "f", "e", "v", "l", "right", "b", "backspace"};
const std::vector<std::string> holdKeys = {"a", "d", "w", "q", "up", "down"};

bool isOneOf(const std::string& name, const std::vector<std::string>& names) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "" : ", ") + n;
  return text;
}

}  // namespace

ScriptedInput ScriptedInput::fromFile(const std::string& path) {
  const std::string text = sandbox::readTextFile(path);
  ScriptedInput script;
  try {
    prescanJson(text, path);
    nlohmann::json document;
    try {
      document = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw SceneError(path, "", std::string("invalid JSON: ") + e.what());
    }
    JsonFields root(document, path, "");
    const nlohmann::json& events = root.require("events", "an array of events");
    if (!events.is_array()) root.failValue("events", "an array of events", events);
    root.rejectUnknownFields();
    for (size_t i = 0; i < events.size(); ++i) {
      JsonFields e(events[i], path, "events[" + std::to_string(i) + "]");
      Event event;
      const auto frame = e.integer("frame", 1);
      if (!frame) e.fail("frame", "missing; expected the frame it happens in (from 1)");
      event.frame = *frame;
      auto at = [&] {
        const auto point = e.vector<2>("at");
        if (!point) e.fail("at", "missing; expected [x, y] in window pixels");
        event.x = float(point->x());
        event.y = float(point->y());
      };
      if (const auto key = e.string("key")) {
        if (!isOneOf(*key, pressKeys)) e.failValue("key", "one of " + joined(pressKeys), *key);
        event.kind = Event::Kind::Key;
        event.name = *key;
      } else if (const auto hold = e.string("hold")) {
        if (!isOneOf(*hold, holdKeys)) e.failValue("hold", "one of " + joined(holdKeys), *hold);
        event.kind = Event::Kind::Hold;
        event.name = *hold;
        event.frames = e.integer("frames", 1).value_or(1);
      } else if (const auto mouse = e.string("mouse")) {
        if (*mouse == "press") event.kind = Event::Kind::MousePress;
        else if (*mouse == "move") event.kind = Event::Kind::MouseMove;
        else if (*mouse == "release") event.kind = Event::Kind::MouseRelease;
        else e.failValue("mouse", "press, move or release", *mouse);
        if (event.kind != Event::Kind::MouseRelease) at();
      } else if (const auto scroll = e.number("scroll")) {
        event.kind = Event::Kind::Scroll;
        event.scroll = float(*scroll);
      } else {
        e.fail("", "expected one of key, hold, mouse or scroll");
      }
      e.rejectUnknownFields();
      script.events_.push_back(event);
    }
  } catch (const SceneError& e) {
    throw sandbox::CommandError(std::string("--input: ") + e.what(), sandbox::exitBadInput);
  }
  std::stable_sort(script.events_.begin(), script.events_.end(),
                   [](const Event& a, const Event& b) { return a.frame < b.frame; });
  return script;
}

long ScriptedInput::lastFrame() const {
  long last = 0;
  for (const Event& e : events_) last = std::max(last, e.frame + (e.kind == Event::Kind::Hold ? e.frames : 0));
  return last;
}

void ScriptedInput::apply(long frame, WindowInput& input) {
  const float previousX = mouseX_, previousY = mouseY_;
  bool moved = false;
  for (const Event& e : events_) {
    if (e.kind == Event::Kind::Hold) {
      if (frame < e.frame || frame >= e.frame + e.frames) continue;
      if (e.name == "a") input.swing = -1.0f;
      if (e.name == "d") input.swing = 1.0f;
      if (e.name == "w") input.reel = -1.0f;
      if (e.name == "q") input.reel = 1.0f;
      if (e.name == "up") input.aim = 1.0f;
      if (e.name == "down") input.aim = -1.0f;
      continue;
    }
    if (e.frame != frame) continue;
    switch (e.kind) {
      case Event::Kind::Key:
        if (e.name == "space") input.togglePlay = true;
        if (e.name == "s" || e.name == "right") input.stepOnce = true;
        if (e.name == "b" || e.name == "backspace") input.stepBack = true;
        if (e.name == "r") input.restart = true;
        if (e.name == "f") input.fire = true;
        if (e.name == "e") input.explode = true;
        if (e.name == "v") input.toggleRecording = true;
        if (e.name == "l") input.reload = true;
        break;
      case Event::Kind::MousePress:
        mouseDown_ = true;
        input.leftPressed = true;
        mouseX_ = e.x;
        mouseY_ = e.y;
        moved = true;
        break;
      case Event::Kind::MouseMove:
        mouseX_ = e.x;
        mouseY_ = e.y;
        moved = true;
        break;
      case Event::Kind::MouseRelease:
        mouseDown_ = false;
        input.leftReleased = true;
        break;
      case Event::Kind::Scroll: input.scroll += e.scroll; break;
      case Event::Kind::Hold: break;
    }
  }
  if (moved || mouseDown_ || input.leftReleased) {
    input.mouseX = mouseX_;
    input.mouseY = mouseY_;
    input.leftDown = mouseDown_;
    if (mouseDown_ && !input.leftPressed) {
      input.dragX += mouseX_ - previousX;
      input.dragY += mouseY_ - previousY;
    }
  }
}

}  // namespace tether::window
