#pragma once
// What the renderer draws: a flat list of primitives in world coordinates (metres).
// The sandbox builds it from a world with a pure function (sandbox/drawing/SceneDrawing.h);
// the renderer knows nothing of bodies, constraints or solvers.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace tether::render {

using Vec3 = Eigen::Vector3f;
using Mat3 = Eigen::Matrix3f;

struct Colour {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
};

struct SolidBox {
  Vec3 centre;
  Mat3 rotation;  // columns: the box's axes in world space
  Vec3 halfExtents;
  Colour colour;
};

struct SolidSphere {
  Vec3 centre;
  float radius = 0.0f;
  Colour colour;
};

// A cylinder from one point to another with round ends of the same radius: capsules,
// and the rods and rope segments between anchors.
struct Tube {
  Vec3 from, to;
  float radius = 0.0f;
  Colour colour;
  bool roundEnds = true;
};

// Text attached to a point in the world, drawn centred on its projection.
struct Label {
  Vec3 anchor;
  std::string text;
  Colour colour;
};

// A named colour of a legend (a kind of constraint and the colour it is drawn in).
struct LegendEntry {
  std::string name;
  Colour colour;
};

// The legend: a colour bar with its range, for a scene coloured by a quantity, or (with
// entries) the named colours of a scene coloured by kind.
struct Legend {
  bool visible = false;
  std::string title;
  float minimum = 0.0f;
  float maximum = 1.0f;
  std::vector<LegendEntry> entries;  // empty: a colour bar
};

struct DrawList {
  int dimension = 3;
  std::vector<SolidBox> boxes;
  std::vector<SolidSphere> spheres;
  std::vector<Tube> tubes;
  // Drawn over everything else, so what is selected shows through bodies in front of it.
  std::vector<SolidSphere> frontSpheres;
  std::vector<Tube> frontTubes;
  std::vector<Label> labels;
  std::vector<std::string> overlayLines;  // drawn in a strip along the top, one per line
  Legend legend;
  Eigen::AlignedBox3f bounds;             // of everything in the list
};

}  // namespace tether::render
