#include "physics/collision/Collide.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/collision/SegmentChain.h"

namespace tether {

namespace {

template <int D>
using Vec = typename Space<D>::Vec;

// Sphere B against sphere A: along the line of centres.
template <int D>
void sphereSphere(const Body<D>& a, int ia, const Body<D>& b, int ib, double margin, std::vector<ContactPoint<D>>& out) {
  const Vec<D> d = b.position - a.position;
  const double distance = d.norm();
  const double separation = distance - a.shape.radius - b.shape.radius;
  if (separation > margin) return;
  const Vec<D> n = distance > 0.0 ? Vec<D>(d / distance) : Vec<D>(Vec<D>::UnitY());
  out.push_back({ia, ib, n, a.position + a.shape.radius * n, b.position - b.shape.radius * n, separation, 0});
}

// Sphere B against box A: the closest point of the box to the sphere's centre, in the
// box's frame (clamp the centre to the box). A centre inside the box is pushed out
// through the nearest face.
template <int D>
void sphereBox(const Body<D>& box, int ia, const Body<D>& sphere, int ib, double margin, std::vector<ContactPoint<D>>& out) {
  const Vec<D> half = box.shape.halfExtents;
  const Vec<D> centre = box.localPoint(sphere.position);
  Vec<D> closest = centre.cwiseMax(-half).cwiseMin(half);
  Vec<D> normal;
  double distance;
  if (closest == centre) {  // inside: the face with the least depth
    int axis = 0;
    double least = half[0] - std::abs(centre[0]);
    for (int k = 1; k < D; ++k) {
      const double depth = half[k] - std::abs(centre[k]);
      if (depth < least) least = depth, axis = k;
    }
    normal = Vec<D>::Zero();
    normal[axis] = centre[axis] >= 0.0 ? 1.0 : -1.0;
    closest[axis] = normal[axis] * half[axis];
    distance = -least;
  } else {
    const Vec<D> d = centre - closest;
    distance = d.norm();
    normal = d / distance;
  }
  const double separation = distance - sphere.shape.radius;
  if (separation > margin) return;
  const Vec<D> n = box.arm(normal);
  out.push_back({ia, ib, n, box.worldPoint(closest), sphere.position - sphere.shape.radius * n, separation, 0});
}

// Sphere B against plane A.
template <int D>
void spherePlane(const Body<D>& plane, int ia, const Body<D>& sphere, int ib, double margin, std::vector<ContactPoint<D>>& out) {
  const Vec<D> n = plane.arm(plane.shape.normal);
  const double height = (sphere.position - plane.position).dot(n);
  const double separation = height - sphere.shape.radius;
  if (separation > margin) return;
  out.push_back({ia, ib, n, Vec<D>(sphere.position - height * n), Vec<D>(sphere.position - sphere.shape.radius * n), separation, 0});
}

// Box B against plane A: every vertex of the box within the margin of the plane.
template <int D>
void boxPlane(const Body<D>& plane, int ia, const Body<D>& box, int ib, double margin, std::vector<ContactPoint<D>>& out) {
  const Vec<D> n = plane.arm(plane.shape.normal);
  for (int vertex = 0; vertex < (1 << D); ++vertex) {
    Vec<D> local = box.shape.halfExtents;
    for (int k = 0; k < D; ++k) {
      if (vertex & (1 << k)) local[k] = -local[k];
    }
    const Vec<D> point = box.worldPoint(local);
    const double separation = (point - plane.position).dot(n);
    if (separation > margin) continue;
    out.push_back({ia, ib, n, Vec<D>(point - separation * n), point, separation, vertex});
  }
}

// Box against box, 2D only: the separating axis test on the four face normals, then the
// incident edge clipped against the reference face (Catto, Box2D-Lite and b2CollidePolygons).
//   separation along a face normal n of box R:  s = min over the other box's vertices
//   of n . (v - p_face); the contact's normal is the face with the largest s (the least
//   overlap); the other box's edge most against n is clipped to the face's side planes,
//   and each clipped point with s below the margin is a contact point.
struct Box2 {
  Vec<2> centre;
  Vec<2> axis[2];  // unit, world
  Vec<2> half;

  explicit Box2(const Body<2>& b) : centre(b.position), half(b.shape.halfExtents) {
    axis[0] = b.arm(Vec<2>::UnitX());
    axis[1] = b.arm(Vec<2>::UnitY());
  }
  // Face f = 0..3: normals +x, +y, -x, -y of the box frame.
  Vec<2> normal(int f) const { return (f < 2 ? 1.0 : -1.0) * axis[f % 2]; }
  double extent(int f) const { return half[f % 2]; }
  Vec<2> vertex(int v) const {  // counter-clockwise from (+x, +y)
    static const double sx[4] = {1, -1, -1, 1}, sy[4] = {1, 1, -1, -1};
    return centre + sx[v] * half.x() * axis[0] + sy[v] * half.y() * axis[1];
  }
};

// The face of r with the largest separation from o, and that separation.
double largestSeparation(const Box2& r, const Box2& o, int& face) {
  double best = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < 4; ++f) {
    const Vec<2> n = r.normal(f);
    const double planeOffset = n.dot(r.centre) + r.extent(f);
    double deepest = std::numeric_limits<double>::infinity();
    for (int v = 0; v < 4; ++v) deepest = std::min(deepest, n.dot(o.vertex(v)) - planeOffset);
    if (deepest > best) best = deepest, face = f;
  }
  return best;
}

void boxBox(const Body<2>& a, int ia, const Body<2>& b, int ib, double margin, std::vector<ContactPoint<2>>& out) {
  const Box2 boxA(a), boxB(b);
  int faceA = 0, faceB = 0;
  const double separationA = largestSeparation(boxA, boxB, faceA);
  if (separationA > margin) return;
  const double separationB = largestSeparation(boxB, boxA, faceB);
  if (separationB > margin) return;
  // Prefer A's face unless B's is clearly better, so the choice does not flicker.
  const bool referenceIsA = separationB <= separationA + 1e-3 * std::max(boxA.half.maxCoeff(), boxB.half.maxCoeff()) ;
  const Box2& reference = referenceIsA ? boxA : boxB;
  const Box2& incident = referenceIsA ? boxB : boxA;
  const int face = referenceIsA ? faceA : faceB;
  const Vec<2> n = reference.normal(face);
  // The incident edge: the one whose normal points most against n.
  int edge = 0;
  double mostAgainst = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 4; ++f) {
    const double d = incident.normal(f).dot(n);
    if (d < mostAgainst) mostAgainst = d, edge = f;
  }
  // Edge f of the box runs between the two vertices on that face.
  static const int faceVertices[4][2] = {{3, 0}, {0, 1}, {1, 2}, {2, 3}};
  Vec<2> clip[2] = {incident.vertex(faceVertices[edge][0]), incident.vertex(faceVertices[edge][1])};
  // Clip to the reference face's two side planes, t . p <= extent along the face tangent.
  const Vec<2> tangent(-n.y(), n.x());
  const double sideExtent = reference.extent(face + 1);
  const double centreAlong = tangent.dot(reference.centre);
  for (const double side : {1.0, -1.0}) {
    const double limit = side * centreAlong + sideExtent;
    const double d0 = side * tangent.dot(clip[0]) - limit, d1 = side * tangent.dot(clip[1]) - limit;
    if (d0 > 0.0 && d1 > 0.0) return;  // wholly beside the face
    if (d0 > 0.0) clip[0] = clip[0] + (d0 / (d0 - d1)) * (clip[1] - clip[0]);
    else if (d1 > 0.0) clip[1] = clip[1] + (d1 / (d1 - d0)) * (clip[0] - clip[1]);
  }
  const double faceOffset = n.dot(reference.centre) + reference.extent(face);
  for (int k = 0; k < 2; ++k) {
    const double separation = n.dot(clip[k]) - faceOffset;
    if (separation > margin) continue;
    const Vec<2> onFace = clip[k] - separation * n;
    const int feature = 1 + face * 8 + edge * 2 + k + (referenceIsA ? 0 : 32);
    if (referenceIsA) out.push_back({ia, ib, n, onFace, clip[k], separation, feature});
    else out.push_back({ia, ib, Vec<2>(-n), clip[k], onFace, separation, feature});
  }
}

// Circle B against chain A (2D): one contact per feature of the outline the circle is
// in front of and within the margin of, in the circle centre's Voronoi regions of the
// chain (Ericson, Real-Time Collision Detection, 5.1), one-sided:
//   segment k from a to b, n its outward normal, c the centre (chain frame):
//     d = (c - a) . n (height above the segment's line), t = (c - a) . e / |e|^2
//     0 <= t <= 1: the face, normal n, separation d - r
//   vertex k (t < 0 on segment k, t > 1 on the segment before it), convex only: the
//     vertex itself, normal (c - v) / |c - v|, separation |c - v| - r
// A concave vertex has no region of its own in the air: its two faces cover it. A centre
// more than half a radius behind a segment's line is on the far side of the ground (a
// thin wall's other face), not in it, and is left alone.
void sphereChain(const Body<2>& ground, int ia, const Body<2>& circle, int ib, double margin,
                 std::vector<ContactPoint<2>>& out) {
  const SegmentChain& chain = *ground.shape.chain;
  const double r = circle.shape.radius;
  const Vec<2> c = ground.localPoint(circle.position);
  const double reach = r + margin;
  if ((c.array() < chain.low.array() - reach).any() || (c.array() > chain.high.array() + reach).any()) return;
  auto add = [&](const Vec<2>& onChain, const Vec<2>& localNormal, double distance, int feature) {
    const Vec<2> n = ground.arm(localNormal);
    out.push_back({ia, ib, n, ground.worldPoint(onChain), Vec<2>(circle.position - r * n), distance - r, feature});
  };
  for (int k = 0; k < chain.segmentCount(); ++k) {
    const Vec<2>& a = chain.segmentStart(k);
    const Vec<2>& n = chain.normals[size_t(k)];
    const Vec<2> fromA = c - a;
    const double d = fromA.dot(n);
    if (std::abs(d) > reach) continue;  // farther than that from every point of the segment
    const Vec<2> e = chain.segmentEnd(k) - a;
    const double along = fromA.dot(e);
    if (along >= 0.0 && along <= e.squaredNorm()) {
      if (d < -0.5 * r) continue;
      add(Vec<2>(a + (along / e.squaredNorm()) * e), n, d, 1 + 2 * k);
    } else if (along < 0.0 && chain.convex[size_t(k)]) {
      const Vec<2> eBefore = a - chain.vertices[size_t(chain.previousVertex[size_t(k)])];
      const double distance = fromA.norm();
      if (fromA.dot(eBefore) > 0.0 && distance <= reach) {
        add(a, distance > 0.0 ? Vec<2>(fromA / distance) : n, distance, 2 + 2 * k);
      }
    }
  }
}

}  // namespace

template <int D>
bool collide(const Body<D>& a, int ia, const Body<D>& b, int ib, double margin, std::vector<ContactPoint<D>>& out) {
  const ShapeType ta = a.shape.type, tb = b.shape.type;
  // Order each pair so that A is the box or plane and B the sphere (or the box on a plane).
  if (ta == ShapeType::Sphere && tb == ShapeType::Sphere) sphereSphere(a, ia, b, ib, margin, out);
  else if (ta == ShapeType::Box && tb == ShapeType::Sphere) sphereBox(a, ia, b, ib, margin, out);
  else if (ta == ShapeType::Sphere && tb == ShapeType::Box) sphereBox(b, ib, a, ia, margin, out);
  else if (ta == ShapeType::Plane && tb == ShapeType::Sphere) spherePlane(a, ia, b, ib, margin, out);
  else if (ta == ShapeType::Sphere && tb == ShapeType::Plane) spherePlane(b, ib, a, ia, margin, out);
  else if (ta == ShapeType::Plane && tb == ShapeType::Box) boxPlane(a, ia, b, ib, margin, out);
  else if (ta == ShapeType::Box && tb == ShapeType::Plane) boxPlane(b, ib, a, ia, margin, out);
  else if constexpr (D == 2) {
    if (ta == ShapeType::Box && tb == ShapeType::Box) boxBox(a, ia, b, ib, margin, out);
    else if (ta == ShapeType::Chain && tb == ShapeType::Sphere) sphereChain(a, ia, b, ib, margin, out);
    else if (ta == ShapeType::Sphere && tb == ShapeType::Chain) sphereChain(b, ib, a, ia, margin, out);
    else return false;
  } else {
    return false;
  }
  return true;
}

template bool collide<2>(const Body<2>&, int, const Body<2>&, int, double, std::vector<ContactPoint<2>>&);
template bool collide<3>(const Body<3>&, int, const Body<3>&, int, double, std::vector<ContactPoint<3>>&);

}  // namespace tether
