#pragma once
// The chain generator: a few lines of scene file for a chain of N links, such as the
// tutorial's rope bridge or a 10,000-link hanging chain.
//
//   { "type": "chain", "count": 10, "prefix": "link",
//     "from": "start", "to": "end",                 (optional bodies at the two ends)
//     "first_position": [20, 0, 0], "spacing": [20, 0, 0],
//     "body":  { "shape": {...}, "inverse_mass": 5 },   (every body field but name and
//                                                        position)
//     "joint": { "type": "distance", "length": 30, "prefix": "rod" } }
//                                                   (every constraint field but name, a, b)
//
// makes bodies link1..linkN at first_position + (i - 1) spacing, and joints
// from-link1, link1-link2, ..., linkN-to named rod1, rod2, ... (prefix "joint" when the
// joint gives none). Optional "from_anchor" / "to_anchor" replace the joint's anchor on
// the end bodies. The generator writes ordinary body and constraint JSON, which the
// scene loader then reads like any other.

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "physics/scene/JsonFields.h"

namespace tether {

struct GeneratedItem {
  nlohmann::json value;
  std::string path;  // where errors in it point: the generator's template
};

struct GeneratedItems {
  std::vector<GeneratedItem> bodies;
  std::vector<GeneratedItem> constraints;
  // The bodies a chain hangs between ("from", "to"), with the field that names them, so
  // that an unknown name is reported there rather than in the joints made from it.
  std::vector<GeneratedItem> endBodies;  // value: the name; path: "generators[0].from"
};

template <int D>
void expandChain(JsonFields& generator, GeneratedItems& out);

}  // namespace tether
