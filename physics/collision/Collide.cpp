#include "physics/collision/Collide.h"

#include <algorithm>
#include <cmath>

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
  else return false;
  return true;
}

template bool collide<2>(const Body<2>&, int, const Body<2>&, int, double, std::vector<ContactPoint<2>>&);
template bool collide<3>(const Body<3>&, int, const Body<3>&, int, double, std::vector<ContactPoint<3>>&);

}  // namespace tether
