#include "sandbox/drawing/SceneDrawing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics/collision/SegmentChain.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/demos/NinjaRope.h"
#include "physics/terrain/Terrain.h"
#include "physics/world/Measures.h"
#include "sandbox/drawing/ConstraintKinds.h"
#include "sandbox/render/ColourMap.h"
#include "sandbox/render/DisplayNumber.h"

namespace tether::sandbox {

namespace {

using render::Colour;
using render::displayNumber;
using render::Mat3;
using render::Vec3;

const Colour dynamicBodyColour{0.91f, 0.58f, 0.29f};
const Colour staticBodyColour{0.42f, 0.47f, 0.53f};
const Colour anchorColour{0.20f, 0.22f, 0.26f};
const Colour labelColour{0.08f, 0.10f, 0.14f};
const Colour highlightColour{0.93f, 0.10f, 0.75f};
const Colour forceColour{0.85f, 0.08f, 0.10f};
const Colour grabColour{0.10f, 0.45f, 0.95f};  // the mouse's pull
// The Worms look: earth, grass on what faces up, a pink worm, a braided rope.
const Colour earthColour{0.70f, 0.50f, 0.32f};
const Colour grassColour{0.36f, 0.70f, 0.24f};
const Colour rockEdgeColour{0.45f, 0.31f, 0.19f};
const Colour wormColour{0.96f, 0.63f, 0.67f};
const Colour eyeColour{1.0f, 1.0f, 1.0f};
const Colour pupilColour{0.05f, 0.05f, 0.07f};
const Colour ropeDarkColour{0.45f, 0.33f, 0.18f};
const Colour hookColour{0.25f, 0.27f, 0.30f};
const Colour aimColour{0.85f, 0.08f, 0.10f};
const Colour blastColour{0.98f, 0.55f, 0.12f};
const Colour blastCoreColour{1.0f, 0.90f, 0.35f};

Vec3 toVec3(const Eigen::Vector2d& v) { return Vec3(float(v.x()), float(v.y()), 0.0f); }
Vec3 toVec3(const Eigen::Vector3d& v) { return v.cast<float>(); }
Mat3 toMatrix(double angle) {
  Mat3 r = Mat3::Identity();
  r.topLeftCorner<2, 2>() = Eigen::Rotation2Df(float(angle)).toRotationMatrix();
  return r;
}
Mat3 toMatrix(const Eigen::Quaterniond& q) { return q.toRotationMatrix().cast<float>(); }

// The half size of a body along each world axis, for bounds and the scene's scale.
template <int D>
float bodyRadius(const Body<D>& body) {
  switch (body.shape.type) {
    case ShapeType::Box: return float(body.shape.halfExtents.norm());
    case ShapeType::Sphere: return float(body.shape.radius);
    case ShapeType::Capsule: return float(body.shape.radius + body.shape.halfLength);
    case ShapeType::Point:
    case ShapeType::Plane:   // unbounded: it does not frame the scene
    case ShapeType::Chain:   // flat ground: framed by its outline's box (bodyBounds)
      return 0.0f;
  }
  return 0.0f;
}

// What a body covers, for the frame: its radius about its centre, or a chain's box.
template <int D>
Eigen::AlignedBox3f bodyBounds(const Body<D>& body, float atLeast) {
  Eigen::AlignedBox3f box;
  if constexpr (D == 2) {
    if (body.shape.type == ShapeType::Chain) {
      const SegmentChain& chain = *body.shape.chain;
      for (const auto& corner : {chain.low, chain.high, Eigen::Vector2d(chain.low.x(), chain.high.y()),
                                 Eigen::Vector2d(chain.high.x(), chain.low.y())}) {
        box.extend(toVec3(body.worldPoint(corner)));
      }
      return box;
    }
  }
  const float r = std::max(bodyRadius(body), atLeast);
  box.extend(toVec3(body.position) - Vec3::Constant(r));
  box.extend(toVec3(body.position) + Vec3::Constant(r));
  return box;
}

// The sizes everything else is drawn at, from the bodies: a rod's radius is a small
// fraction of the scene, and never thicker than a quarter of the smallest body.
struct Scale {
  float rod = 0.05f;
  float point = 0.1f;
  float frontZ = 0.0f;  // 2D: constraints are drawn in front of every body
  float groundFront = 0.0f;  // 2D: the front face of a terrain's ground
  float outline = 0.0f;      // radius of a chain's outline
};

template <int D>
Scale sceneScale(const World<D>& world) {
  Eigen::AlignedBox3f box;
  float smallest = std::numeric_limits<float>::infinity(), deepest = 0.0f;
  for (const Body<D>& body : world.bodies()) {
    const float r = bodyRadius(body);
    box.extend(bodyBounds(body, 0.0f));
    if (r > 0.0f) smallest = std::min(smallest, r);
    deepest = std::max(deepest, r);
  }
  Scale scale;
  const float diagonal = box.isEmpty() ? 1.0f : std::max(box.sizes().norm(), 1e-3f);
  scale.rod = 0.004f * diagonal;
  if (std::isfinite(smallest)) scale.rod = std::min(scale.rod, 0.25f * smallest);
  scale.point = std::max(2.5f * scale.rod, 0.008f * diagonal);
  scale.frontZ = deepest + 3.0f * scale.rod;
  scale.outline = 0.7f * scale.rod;
  if constexpr (D == 2) {
    if (const Terrain* terrain = findTerrain(world)) {
      // The grass a cell and a half thick, whatever the rods are.
      scale.outline = 0.75f * float(terrain->bitmap().cellSize);
      scale.groundFront = 0.5f * std::max(float(terrain->bitmap().cellSize), scale.rod);
    }
  }
  return scale;
}

template <int D>
void addBody(render::DrawList& list, const Body<D>& body, const Scale& scale) {
  const Colour colour = body.isStatic() ? staticBodyColour : dynamicBodyColour;
  const Vec3 centre = toVec3(body.position);
  const Mat3 rotation = toMatrix(body.rotation);
  switch (body.shape.type) {
    case ShapeType::Box: {
      Vec3 half = Vec3::Zero();
      half.head<D>() = body.shape.halfExtents.template cast<float>();
      // A 2D box is drawn as a slab a little thinner than its smaller side.
      if constexpr (D == 2) half.z() = 0.3f * std::min(half.x(), half.y());
      list.boxes.push_back({centre, rotation, half, colour});
      break;
    }
    case ShapeType::Sphere:
      list.spheres.push_back({centre, float(body.shape.radius), colour});
      // A spoke shows a 2D circle turning.
      if constexpr (D == 2) {
        const float r = float(body.shape.radius);
        list.tubes.push_back({centre + Vec3(0, 0, 1.02f * r), centre + rotation * Vec3(0.9f * r, 0, 0) + Vec3(0, 0, 1.02f * r),
                              0.08f * r, anchorColour, true});
      }
      break;
    case ShapeType::Capsule: {
      const Vec3 axis = rotation * Vec3(float(body.shape.halfLength), 0, 0);
      list.tubes.push_back({centre - axis, centre + axis, float(body.shape.radius), colour, true});
      break;
    }
    case ShapeType::Point:
      list.spheres.push_back({centre, scale.point, colour});
      break;
    case ShapeType::Plane: {
      // A wide slab whose top face is the plane (the grid shows where it goes on).
      const Vec3 normal = rotation * toVec3(body.shape.normal).normalized();
      const Mat3 along = Eigen::Quaternionf::FromTwoVectors(Vec3::UnitY(), normal).toRotationMatrix();
      const float thickness = 40.0f * scale.rod;
      const Vec3 half(2000.0f * scale.rod, thickness, D == 2 ? 0.5f * thickness : 2000.0f * scale.rod);
      list.boxes.push_back({centre - thickness * normal, along, half, colour});
      return;
    }
    case ShapeType::Chain:
      // The outline itself: a terrain's ground is filled in by addTerrain.
      if constexpr (D == 2) {
        const SegmentChain& chain = *body.shape.chain;
        for (int k = 0; k < chain.segmentCount(); ++k) {
          const bool facesUp = body.arm(chain.normals[size_t(k)]).y() > 0.35;
          list.tubes.push_back({toVec3(body.worldPoint(chain.segmentStart(k))) + Vec3(0, 0, scale.groundFront),
                                toVec3(body.worldPoint(chain.segmentEnd(k))) + Vec3(0, 0, scale.groundFront),
                                scale.outline, facesUp ? grassColour : rockEdgeColour, true});
        }
      }
      break;
  }
  list.bounds.extend(bodyBounds(body, scale.point));
}

// A terrain's solid cells, filled in: each row's runs of solid cells as one slab, its
// shade varying a little with height like strata (a run is one colour, so rows stay
// whole boxes).
void addTerrain(render::DrawList& list, const Terrain& terrain, const Scale& scale) {
  const TerrainBitmap& bitmap = terrain.bitmap();
  const float cell = float(bitmap.cellSize);
  for (int j = 0; j < bitmap.height; ++j) {
    const float shade = 0.9f + 0.1f * std::sin(0.45f * float(j)) * std::sin(0.13f * float(j) + 1.0f);
    const Colour colour{earthColour.r * shade, earthColour.g * shade, earthColour.b * shade};
    for (int i = 0; i < bitmap.width;) {
      if (!bitmap.isSolid(i, j)) {
        ++i;
        continue;
      }
      int end = i;
      while (end < bitmap.width && bitmap.isSolid(end, j)) ++end;
      const Eigen::Vector2d low = bitmap.origin + bitmap.cellSize * Eigen::Vector2d(double(i), double(j));
      const Eigen::Vector2d high = bitmap.origin + bitmap.cellSize * Eigen::Vector2d(double(end), double(j + 1));
      list.boxes.push_back({toVec3(Eigen::Vector2d(0.5 * (low + high))), Mat3::Identity(),
                            Vec3(0.5f * cell * float(end - i), 0.5f * cell, scale.groundFront), colour});
      i = end;
    }
  }
}

// A slack rope hangs as a parabola whose arc length is the rope's length: for a chord d
// and spare length L - d, the sag s satisfies L ~ d + 8 s^2 / (3 d). Its points from a
// to b, appended to points (a itself is not).
void appendSaggingRope(std::vector<Vec3>& points, const Vec3& a, const Vec3& b, float maxLength, const Vec3& down) {
  const Vec3 chord = b - a;
  const float d = chord.norm();
  Vec3 sagDirection = down - (d > 0 ? chord.dot(down) / (d * d) : 0.0f) * chord;
  if (sagDirection.norm() < 1e-6f) sagDirection = Vec3::UnitX();
  sagDirection.normalize();
  const float sag = std::min(std::sqrt(std::max(0.0f, 3.0f * d * (maxLength - d) / 8.0f)), 0.5f * maxLength);
  constexpr int segments = 16;
  for (int i = 1; i <= segments; ++i) {
    const float t = float(i) / float(segments);
    points.push_back(a + t * chord + 4.0f * sag * t * (1.0f - t) * sagDirection);
  }
}

void addSaggingRope(render::DrawList& list, const Vec3& a, const Vec3& b, float maxLength, const Vec3& down,
                    float radius, const Colour& colour) {
  std::vector<Vec3> points = {a};
  appendSaggingRope(points, a, b, maxLength, down);
  for (size_t i = 1; i < points.size(); ++i) list.tubes.push_back({points[i - 1], points[i], radius, colour, true});
}

// A braided rope along a polyline: lengths of three radii alternating light and dark
// (counted along the whole rope, so the braid runs on across its bends).
void addBraidedRope(render::DrawList& list, const std::vector<Vec3>& points, float radius, const Colour& light,
                    const Colour& dark) {
  const float stripe = 3.0f * radius;
  float travelled = 0.0f;
  for (size_t i = 1; i < points.size(); ++i) {
    const Vec3 a = points[i - 1], b = points[i];
    const float length = (b - a).norm();
    float from = 0.0f;
    while (from < length) {
      // The stripe this piece is in (a hair past its start, so a boundary is not met twice).
      const float stripeIndex = std::floor((travelled + from) / stripe + 1e-3f);
      const float to = std::min(length, std::max((stripeIndex + 1.0f) * stripe - travelled, from + 0.1f * stripe));
      const bool isDark = int(stripeIndex) % 2 == 1;
      list.tubes.push_back({a + (from / length) * (b - a), a + (to / length) * (b - a), radius, isDark ? dark : light, true});
      from = to;
    }
    travelled += length;
  }
}

// A spring as a zigzag coil of a few turns between its anchors, across the line by a
// fixed width (in 3D in the plane of the line and the y axis, or x when the line is
// vertical).
void addCoil(render::DrawList& list, const Vec3& a, const Vec3& b, float width, float radius, const Colour& colour) {
  const Vec3 line = b - a;
  Vec3 across = line.cross(Vec3::UnitZ());
  if (across.norm() < 1e-6f) across = line.cross(Vec3::UnitX());
  across = across.normalized() * width;
  constexpr int zigs = 12;
  Vec3 previous = a;
  for (int i = 1; i <= zigs + 1; ++i) {
    // Straight leads at both ends, zigzag between.
    const float t = (float(i) - 0.5f) / float(zigs);
    Vec3 point = i == zigs + 1 ? b : Vec3(a + std::clamp(t, 0.0f, 1.0f) * line + ((i % 2) ? 1.0f : -1.0f) * across);
    if (i == zigs + 1) point = b;
    list.tubes.push_back({previous, point, radius, colour, true});
    previous = point;
  }
}

// A broken constraint, whatever its kind or the colouring: a ball in the broken kind's
// colour at each of its anchors and, once they have come apart, a short stub from each
// towards the other (a third of the way, at most a few rod widths): two dangling halves.
void addBrokenConstraint(render::DrawList& list, const Vec3& pa, const Vec3& pb, const Scale& scale) {
  const Colour colour = kindColour("broken");
  const Vec3 gap = pb - pa;
  const float length = gap.norm();
  if (length > 0.5f * scale.rod) {
    const Vec3 stub = gap / length * std::min(length / 3.0f, 6.0f * scale.rod);
    list.tubes.push_back({pa, Vec3(pa + stub), 0.6f * scale.rod, colour, true});
    list.tubes.push_back({pb, Vec3(pb - stub), 0.6f * scale.rod, colour, true});
  }
  for (const Vec3& anchor : {pa, pb}) list.spheres.push_back({anchor, 1.4f * scale.rod, colour});
}

// A constraint drawn in `colour`: its value's (|C|, |lambda|) or its kind's.
template <int D>
void addConstraint(render::DrawList& list, const World<D>& world, const Constraint<D>& constraint,
                   const Scale& scale, const Colour& colour) {
  const Body<D>& a = world.bodies()[size_t(constraint.bodyA())];
  const Body<D>& b = world.bodies()[size_t(constraint.bodyB())];
  Vec3 pa = toVec3(a.worldPoint(constraint.anchorA())), pb = toVec3(b.worldPoint(constraint.anchorB()));
  if constexpr (D == 2) pa.z() = pb.z() = scale.frontZ;
  const std::string type = constraint.typeName();
  const auto* ropeConstraint = dynamic_cast<const RopeConstraint<D>*>(&constraint);
  if (ropeConstraint && !ropeConstraint->attached()) return;  // a released ninja rope
  if (type == "orientation") return;                           // no points to draw
  if (constraint.broken()) {  // snapped (BreakLimit.h): two stubs, one on each body
    addBrokenConstraint(list, pa, pb, scale);
    return;
  }
  if (type == "mouse") {  // the grab: a thin line from the cursor to the point pulled, in front
    list.frontTubes.push_back({pa, pb, 0.35f * scale.rod, grabColour, false});
    list.spheres.push_back({pb, 1.4f * scale.rod, grabColour});
    return;  // the cursor does not frame the scene
  }
  if (type == "spring") {
    addCoil(list, pa, pb, 3.0f * scale.rod, 0.5f * scale.rod, colour);
    for (const Vec3& anchor : {pa, pb}) list.spheres.push_back({anchor, 1.4f * scale.rod, anchorColour});
  } else if (type == "ball_socket" || type == "hinge" || type == "weld" || type == "prismatic") {
    if ((pb - pa).norm() > 0.5f * scale.rod) list.tubes.push_back({pa, pb, 0.5f * scale.rod, anchorColour, true});
    list.spheres.push_back({pa, 1.8f * scale.rod, colour});
  } else {
    const bool rope = type == "rope";
    const float radius = rope ? 0.6f * scale.rod : scale.rod;
    const float spare = ropeConstraint ? float(ropeConstraint->maxLength()) - (pb - pa).norm() : 0.0f;
    if (ropeConstraint && spare > 0.5f * radius) {
      Vec3 down = toVec3(world.settings().gravity);
      down = down.norm() > 0 ? Vec3(down.normalized()) : Vec3(-Vec3::UnitY());
      addSaggingRope(list, pa, pb, float(ropeConstraint->maxLength()), down, radius, colour);
    } else {
      list.tubes.push_back({pa, pb, radius, colour, true});
    }
    for (const Vec3& anchor : {pa, pb}) list.spheres.push_back({anchor, 1.4f * radius, anchorColour});
  }
  list.bounds.extend(pa);
  list.bounds.extend(pb);
}

// The blast of a crater just carved: a ball of fire the crater's size that shrinks away
// over a third of a second.
void addBlast(render::DrawList& list, const Terrain& terrain, double now, const Scale& scale) {
  constexpr double blastSeconds = 0.35;
  const auto& crater = terrain.lastCrater();
  if (!crater || now < crater->time || now > crater->time + blastSeconds) return;
  const float left = float(1.0 - (now - crater->time) / blastSeconds);
  const Vec3 centre = toVec3(crater->centre) + Vec3(0, 0, scale.frontZ);
  const float radius = float(crater->radius);
  const float outer = radius * (0.4f + 0.6f * left);
  list.spheres.push_back({centre, outer, blastColour});
  list.spheres.push_back({centre + Vec3(0, 0, outer), 0.6f * outer * left, blastCoreColour});  // in front of it
}

// The ninja rope as a rope: braided, from the hook over every corner it is wrapped round
// to the worm, sagging when slack; a grapple at the hook with its claws in the ground.
// Coloured by a value, the braid's dark strands take the rope constraint's colour.
void addNinjaRope(render::DrawList& list, const World<2>& world, const NinjaRope& rope, const Scale& scale,
                  const Colour& darkStrands) {
  if (!rope.attached()) return;
  const float radius = 0.6f * scale.rod;
  auto front = [&](const Eigen::Vector2d& p) { return Vec3(float(p.x()), float(p.y()), scale.frontZ); };
  const auto& pivots = rope.pivots();
  std::vector<Vec3> points;
  for (const auto& pivot : pivots) points.push_back(front(pivot));
  const Vec3 last = points.back(), worm = front(world.bodies()[size_t(rope.worm())].position);
  if (float(rope.freeLength()) - (worm - last).norm() > 0.5f * radius) {
    Vec3 down = toVec3(world.settings().gravity);
    down = down.norm() > 0 ? Vec3(down.normalized()) : Vec3(-Vec3::UnitY());
    appendSaggingRope(points, last, worm, float(rope.freeLength()), down);
  } else {
    points.push_back(worm);
  }
  addBraidedRope(list, points, radius, kindColour("rope"), darkStrands);
  for (size_t k = 1; k < pivots.size(); ++k) list.spheres.push_back({points[k], 1.3f * radius, ropeDarkColour});
  // The grapple: a ball and three claws spread about the way back along the rope.
  const Vec3 hook = points[0];
  Vec3 back = hook - points[1];
  back = back.norm() > 0.0f ? Vec3(back.normalized()) : Vec3(Vec3::UnitY());
  list.spheres.push_back({hook, 2.2f * radius, hookColour});
  for (const float degrees : {-50.0f, 0.0f, 50.0f}) {
    const Vec3 claw = Eigen::AngleAxisf(degrees * 3.14159265f / 180.0f, Vec3::UnitZ()) * back;
    list.tubes.push_back({hook, hook + 5.0f * radius * claw, 0.7f * radius, hookColour, true});
  }
  for (const Vec3& p : points) list.bounds.extend(p);
}

// The worm as a worm: a pink body on the ground with a tail behind it and a head above,
// two eyes looking along its aim, facing the way it aims (left or right). It is drawn
// upright whatever the turning of the circle it is to the physics.
void addWorm(render::DrawList& list, const Body<2>& body, const Eigen::Vector2d& aim) {
  const float r = float(body.shape.type == ShapeType::Sphere ? body.shape.radius : 0.3);
  const float facing = aim.x() < 0.0 ? -1.0f : 1.0f;
  const Vec3 centre = toVec3(body.position);
  const Vec3 look(float(aim.x()), float(aim.y()), 0.0f);
  const Vec3 tail = centre + r * Vec3(-facing * 0.95f, -0.45f, -0.2f);
  const Vec3 head = centre + r * Vec3(facing * 0.25f, 0.85f, 0.1f);
  list.spheres.push_back({centre + r * Vec3(-facing * 1.45f, -0.7f, -0.3f), 0.32f * r, wormColour});
  list.spheres.push_back({tail, 0.58f * r, wormColour});
  list.spheres.push_back({centre, r, wormColour});
  list.spheres.push_back({head, 0.8f * r, wormColour});
  for (const float side : {0.05f, 0.5f}) {
    const Vec3 eye = head + r * Vec3(facing * side, 0.28f, 0.62f);
    list.spheres.push_back({eye, 0.27f * r, eyeColour});
    list.spheres.push_back({eye + r * (0.14f * look + Vec3(0, 0, 0.2f)), 0.12f * r, pupilColour});
  }
  list.bounds.extend(centre - Vec3::Constant(1.6f * r));
  list.bounds.extend(centre + Vec3::Constant(1.9f * r));
}

// The aim while the rope is not hooked, as in Worms: a dashed red line from the worm and
// a cross-hair at its end.
void addAim(render::DrawList& list, const Body<2>& body, const Eigen::Vector2d& aim, const Scale& scale) {
  const float r = float(body.shape.type == ShapeType::Sphere ? body.shape.radius : 0.3);
  const Vec3 from = toVec3(body.position) + Vec3(0, 0, scale.frontZ);
  const Vec3 direction(float(aim.x()), float(aim.y()), 0.0f);
  const float width = 0.1f * r;
  for (float along = 1.4f * r; along < 5.6f * r; along += 0.7f * r) {
    list.frontTubes.push_back({from + along * direction, from + (along + 0.4f * r) * direction, width, aimColour, true});
  }
  const Vec3 cross = from + 6.4f * r * direction;
  for (const Vec3& arm : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(0, -1, 0)}) {
    list.frontTubes.push_back({cross + 0.25f * r * arm, cross + 0.75f * r * arm, width, aimColour, true});
  }
  list.frontSpheres.push_back({cross, 1.3f * width, aimColour});
  list.bounds.extend(cross - Vec3::Constant(r));
  list.bounds.extend(cross + Vec3::Constant(r));
}

// Contacts of the step: a dot at each point and a short line along its normal, so a
// contact can be seen to appear and go.
template <int D>
void addContacts(render::DrawList& list, const World<D>& world, const Scale& scale) {
  for (const auto& contact : world.contacts()) {
    const Body<D>& b = world.bodies()[size_t(contact->bodyB())];
    Vec3 p = toVec3(b.worldPoint(contact->anchorB()));
    if constexpr (D == 2) p.z() = scale.frontZ;
    const Vec3 n = toVec3(contact->normal());
    const Colour contactColour = kindColour("contact");
    list.frontSpheres.push_back({p, 1.2f * scale.rod, contactColour});
    list.frontTubes.push_back({p, p + 5.0f * scale.rod * n, 0.4f * scale.rod, contactColour, false});
  }
}

template <int D>
double impulseMagnitude(const Constraint<D>& constraint) {
  double sum = 0.0;
  for (int i = 0; i < constraint.rowCount(); ++i) sum += constraint.lastStepImpulse()[size_t(i)] * constraint.lastStepImpulse()[size_t(i)];
  return std::sqrt(sum);
}

// What a constraint is coloured by: |C| or |lambda| of the last step.
template <int D>
double colourValue(const World<D>& world, const Constraint<D>& constraint, ColourBy colourBy) {
  if (constraint.broken()) return 0.0;  // holds nothing: drawn in its own colour
  if (colourBy == ColourBy::Error) return constraint.positionError(world.bodies());
  if (colourBy == ColourBy::Impulse) return impulseMagnitude(constraint);
  return 0.0;
}

// The impulse the constraint's rows applied to body b in the substep last solved:
// P = sum over rows of J_b,linear lambda (the rows' linear blocks are the directions).
template <int D>
Vec3 impulseOnBodyB(const World<D>& world, int constraintIndex) {
  const auto& constraint = *world.constraints()[size_t(constraintIndex)];
  Vec3 impulse = Vec3::Zero();
  if (world.rows().empty()) return impulse;
  for (int r = 0; r < constraint.rowsInSolve(); ++r) {
    const Row<D>& row = world.rows()[size_t(world.rowOffset(constraintIndex) + r)];
    impulse += toVec3(typename Space<D>::Vec(row.linearB * row.lambda));
  }
  return impulse;
}

// The selected constraint's force on body b, F = P / h, as an arrow from its anchor
// whose length is F relative to the largest constraint force in the scene.
template <int D>
void addForceArrow(render::DrawList& list, const World<D>& world, int selected, const Scale& scale) {
  float largest = 0.0f;
  for (size_t c = 0; c < world.constraints().size(); ++c) largest = std::max(largest, impulseOnBodyB(world, int(c)).norm());
  const Vec3 impulse = impulseOnBodyB(world, selected);
  if (largest <= 0.0f || impulse.norm() <= 0.0f) return;
  const auto& constraint = *world.constraints()[size_t(selected)];
  Vec3 from = toVec3(world.bodies()[size_t(constraint.bodyB())].worldPoint(constraint.anchorB()));
  if constexpr (D == 2) from.z() = scale.frontZ + scale.rod;
  const float diagonal = list.bounds.isEmpty() ? 1.0f : list.bounds.sizes().norm();
  const Vec3 to = from + impulse.normalized() * (0.2f * diagonal * impulse.norm() / largest + 4.0f * scale.rod);
  list.frontTubes.push_back({from, to, 1.2f * scale.rod, forceColour, false});
  list.frontSpheres.push_back({to, 2.5f * scale.rod, forceColour});
  const double force = double(impulse.norm()) / world.substepLength();
  list.labels.push_back({to, "F = " + displayNumber(force) + " N", forceColour});
}

template <int D>
std::vector<std::string> overlayLines(const World<D>& world, const DrawOptions& options) {
  const auto& s = world.settings();
  char time[96];
  if (world.atStepStart()) {
    std::snprintf(time, sizeof time, "t = %.3f s   step %ld", world.time(), long(world.stepCount()));
  } else {
    std::snprintf(time, sizeof time, "t = %.3f s   inside step %ld: substep %d, iteration %d", world.time(),
                  long(world.stepCount() + 1), world.substep() + 1, world.iterationsDone());
  }
  std::string solver = s.solver.type + ", " + std::to_string(s.solver.iterations) + " iterations, " +
                       std::to_string(s.solver.substeps) + (s.solver.substeps == 1 ? " substep" : " substeps") +
                       ", beta " + displayNumber(s.solver.beta) + ", warm start " + (s.solver.warmStart ? "on" : "off") +
                       stabilisationSuffix(world.solver().stabilisation(s.solver));
  return {options.sceneName, time, solver, "max |C| = " + displayNumber(constraintErrors(world).max)};
}

}  // namespace

template <int D>
render::DrawList buildDrawList(const World<D>& world, const DrawOptions& options) {
  render::DrawList list;
  list.dimension = D;
  const Scale scale = sceneScale(world);
  const NinjaRope* ninjaRope = nullptr;
  if constexpr (D == 2) {
    ninjaRope = findNinjaRope(world);
    if (const Terrain* terrain = findTerrain(world)) {
      addTerrain(list, *terrain, scale);
      addBlast(list, *terrain, world.time(), scale);
    }
  }
  for (size_t b = 0; b < world.bodies().size(); ++b) {
    const Body<D>& body = world.bodies()[b];
    if (body.helper) continue;
    if constexpr (D == 2) {
      if (ninjaRope && int(b) == ninjaRope->worm()) {
        addWorm(list, body, ninjaRope->aim());
        if (!ninjaRope->attached()) addAim(list, body, ninjaRope->aim(), scale);
        continue;
      }
    }
    addBody(list, body, scale);
  }
  addContacts(list, world, scale);

  const auto& constraints = world.constraints();
  const bool byKind = options.colourBy == ColourBy::Type;
  std::vector<double> values(constraints.size(), 0.0);
  double largest = 0.0;
  if (byKind) {
    list.legend.entries = legendEntries(options.legendKinds != 0 ? options.legendKinds : kindsIn(world));
    list.legend.visible = !list.legend.entries.empty();
    list.legend.title = "kinds";
  } else {
    for (size_t i = 0; i < constraints.size(); ++i) values[i] = colourValue(world, *constraints[i], options.colourBy);
    // A run's scale when it is given, so colours mean the same in every frame of it.
    const double runScale = options.colourBy == ColourBy::Error ? options.errorScale : options.impulseScale;
    largest = runScale > 0.0 ? runScale : largestColourValue(world, options.colourBy);
    // Errors at round-off level should look like no error: the scale starts at 0.1 mm
    // (or 1e-4 rad), and at 1e-9 N s for impulses.
    largest = std::max(largest, options.colourBy == ColourBy::Error ? 1e-4 : 1e-9);
    // (a grab alone is not coloured on the scale: it is drawn in its own colour)
    list.legend.visible = std::any_of(constraints.begin(), constraints.end(), [](const auto& c) { return !c->userInput(); });
    list.legend.title = options.colourBy == ColourBy::Error ? "|C|" : "|lambda|";
    list.legend.minimum = 0.0f;
    list.legend.maximum = float(largest);
  }
  for (size_t i = 0; i < constraints.size(); ++i) {
    const float t = largest > 0.0 && std::isfinite(values[i]) ? float(values[i] / largest) : 0.0f;
    const Colour colour = byKind ? kindColour(constraints[i]->typeName()) : render::colourMap(t);
    const bool highlighted = int(i) == options.highlightConstraint;
    if constexpr (D == 2) {
      // The ninja rope is drawn as a rope (and when selected, its row on top as any other).
      if (ninjaRope && constraints[i].get() == &ninjaRope->rope()) {
        addNinjaRope(list, world, *ninjaRope, scale, byKind ? ropeDarkColour : colour);
        if (!highlighted) continue;
      }
    }
    Scale drawScale = scale;
    if (highlighted) drawScale.rod *= 1.8f;
    if (highlighted) {
      render::DrawList front;
      addConstraint(front, world, *constraints[i], drawScale, highlightColour);
      list.frontTubes.insert(list.frontTubes.end(), front.tubes.begin(), front.tubes.end());
      list.frontSpheres.insert(list.frontSpheres.end(), front.spheres.begin(), front.spheres.end());
      list.bounds.extend(front.bounds);
    } else {
      addConstraint(list, world, *constraints[i], drawScale, colour);
    }
  }
  if (options.highlightConstraint >= 0 && size_t(options.highlightConstraint) < constraints.size()) {
    addForceArrow(list, world, options.highlightConstraint, scale);
  }

  // Labels, at most a readable number of them.
  constexpr size_t maxLabels = 80;
  if (options.bodyLabels) {
    for (const Body<D>& body : world.bodies()) {
      if (list.labels.size() >= maxLabels) break;
      if (body.helper) continue;  // not part of the scene (the grab's target)
      // Just above the body: its upward reach (a box's half height, a ball's radius).
      Vec3 anchor = toVec3(body.position);
      anchor.y() += body.shape.type == ShapeType::Box ? float(body.shape.halfExtents.y())
                    : body.shape.type == ShapeType::Point ? scale.point : bodyRadius(body);
      if constexpr (D == 2) anchor.z() = scale.frontZ;
      list.labels.push_back({anchor, body.name, labelColour});
    }
  }
  if (options.constraintLabels) {
    for (const auto& constraint : constraints) {
      if (list.labels.size() >= maxLabels) break;
      const Body<D>& a = world.bodies()[size_t(constraint->bodyA())];
      const Body<D>& b = world.bodies()[size_t(constraint->bodyB())];
      Vec3 middle = 0.5f * (toVec3(a.worldPoint(constraint->anchorA())) + toVec3(b.worldPoint(constraint->anchorB())));
      if constexpr (D == 2) middle.z() = scale.frontZ;
      if (constraint->broken()) {
        list.labels.push_back({middle, constraint->name() + "  broken", labelColour});
        continue;
      }
      list.labels.push_back({middle, constraint->name() + "  C " + displayNumber(constraint->positionError(world.bodies())) +
                                         "  lambda " + displayNumber(impulseMagnitude(*constraint)),
                             labelColour});
    }
  }
  if (options.overlay) list.overlayLines = overlayLines(world, options);
  return list;
}

template <int D>
double largestColourValue(const World<D>& world, ColourBy colourBy) {
  double largest = 0.0;
  if (colourBy == ColourBy::Type) return largest;
  for (const auto& constraint : world.constraints()) {
    if (constraint->userInput()) continue;  // the grab: drawn in its own colour
    const double value = colourValue(world, *constraint, colourBy);
    if (std::isfinite(value)) largest = std::max(largest, value);
  }
  return largest;
}

bool parseColourBy(const std::string& text, ColourBy& colourBy) {
  if (text == "type") colourBy = ColourBy::Type;
  else if (text == "error") colourBy = ColourBy::Error;
  else if (text == "lambda") colourBy = ColourBy::Impulse;
  else return false;
  return true;
}

template double largestColourValue<2>(const World<2>&, ColourBy);
template double largestColourValue<3>(const World<3>&, ColourBy);
template render::DrawList buildDrawList<2>(const World<2>&, const DrawOptions&);
template render::DrawList buildDrawList<3>(const World<3>&, const DrawOptions&);

}  // namespace tether::sandbox
