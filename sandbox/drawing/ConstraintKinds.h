#pragma once
// The kinds of constraint as frames name and colour them: `--colour-by type` draws each
// kind in its own colour, and its legend lists the kinds a scene has, in this order.
// Contacts are a kind too (the green dots and normals of the step's contacts), and so
// are broken constraints (BreakLimit.h: drawn snapped, in their own colour, whatever
// their type).

#include <cstdint>
#include <string>
#include <vector>

#include "physics/world/World.h"
#include "sandbox/render/DrawList.h"

namespace tether::sandbox {

struct ConstraintKind {
  const char* name;      // as the legend says it: "rod", "rope", "pin", ...
  render::Colour colour;
};

// Every kind, in the legend's order.
const std::vector<ConstraintKind>& constraintKinds();

// A set of kinds: bit i for constraintKinds()[i].
using KindSet = std::uint32_t;

// The index of the kind a constraint of this type (Constraint::typeName()) is drawn as,
// or -1 for one that is not drawn (an orientation constraint has no points to draw).
int constraintKindIndex(const std::string& typeName);

// The colour a constraint of this type is drawn in when coloured by kind.
render::Colour kindColour(const std::string& typeName);

// The kinds a world has now: its constraints' and, while there are any, contacts.
template <int D>
KindSet kindsIn(const World<D>& world);

// The legend's entries for a set of kinds.
std::vector<render::LegendEntry> legendEntries(KindSet kinds);

}  // namespace tether::sandbox
