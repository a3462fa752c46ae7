#include "sandbox/drawing/ConstraintKinds.h"

#include <iterator>

namespace tether::sandbox {

namespace {

// The type names (Constraint::typeName()) of each kind, index for index with constraintKinds().
constexpr const char* typeNames[] = {"distance", "rope", "ball_socket", "hinge", "weld", "prismatic", "spring", "contact", "broken"};

}  // namespace

const std::vector<ConstraintKind>& constraintKinds() {
  static const std::vector<ConstraintKind> kinds = {
      {"rod", {0.55f, 0.58f, 0.62f}},        // grey, as rods are drawn
      {"rope", {0.72f, 0.60f, 0.42f}},       // tan
      {"pin", {0.80f, 0.18f, 0.20f}},        // red (a ball-and-socket pivot)
      {"hinge", {0.42f, 0.30f, 0.72f}},      // violet
      {"weld", {0.05f, 0.55f, 0.60f}},       // teal
      {"prismatic", {0.60f, 0.55f, 0.08f}},  // olive
      {"spring", {0.25f, 0.45f, 0.75f}},     // blue
      {"contact", {0.10f, 0.62f, 0.30f}},    // green
      {"broken", {0.95f, 0.40f, 0.05f}},     // orange: a breakable constraint that broke
  };
  return kinds;
}

int constraintKindIndex(const std::string& typeName) {
  for (size_t i = 0; i < std::size(typeNames); ++i) {
    if (typeName == typeNames[i]) return int(i);
  }
  return -1;
}

render::Colour kindColour(const std::string& typeName) {
  const int index = constraintKindIndex(typeName);
  return index >= 0 ? constraintKinds()[size_t(index)].colour : render::Colour{0.55f, 0.58f, 0.62f};
}

template <int D>
KindSet kindsIn(const World<D>& world) {
  KindSet kinds = 0;
  for (const auto& constraint : world.constraints()) {
    const int index = constraintKindIndex(constraint->broken() ? "broken" : constraint->typeName());
    if (index >= 0) kinds |= KindSet(1) << index;
  }
  if (!world.contacts().empty()) kinds |= KindSet(1) << constraintKindIndex("contact");
  return kinds;
}

std::vector<render::LegendEntry> legendEntries(KindSet kinds) {
  std::vector<render::LegendEntry> entries;
  for (size_t i = 0; i < constraintKinds().size(); ++i) {
    if (kinds & (KindSet(1) << i)) entries.push_back({constraintKinds()[i].name, constraintKinds()[i].colour});
  }
  return entries;
}

template KindSet kindsIn<2>(const World<2>&);
template KindSet kindsIn<3>(const World<3>&);

}  // namespace tether::sandbox
