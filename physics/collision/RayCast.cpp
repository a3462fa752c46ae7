#include "physics/collision/RayCast.h"

#include <cmath>
#include <limits>

#include "physics/collision/SegmentChain.h"

namespace tether {

namespace {

template <int D>
using VecOf = typename Space<D>::Vec;

// Distance along the ray to the body's surface and the surface normal there, if hit.
template <int D>
bool hitBody(const Body<D>& body, const VecOf<D>& origin, const VecOf<D>& direction, double& t, VecOf<D>& normal) {
  switch (body.shape.type) {
    case ShapeType::Box: {
      const VecOf<D> o = body.localPoint(origin);
      const VecOf<D> d = Space<D>::inverseRotate(body.rotation, direction);
      const VecOf<D>& h = body.shape.halfExtents;
      double enter = 0.0, exit = std::numeric_limits<double>::infinity();
      int enterAxis = -1;
      for (int k = 0; k < D; ++k) {
        if (std::abs(d[k]) < 1e-300) {
          if (std::abs(o[k]) > h[k]) return false;  // parallel to the slab and outside it
          continue;
        }
        double t0 = (-h[k] - o[k]) / d[k], t1 = (h[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        if (t0 > enter) enter = t0, enterAxis = k;
        exit = std::min(exit, t1);
        if (enter > exit) return false;
      }
      if (enterAxis < 0) return false;  // the origin is inside the box
      VecOf<D> n = VecOf<D>::Zero();
      n[enterAxis] = d[enterAxis] > 0.0 ? -1.0 : 1.0;
      t = enter;
      normal = body.arm(n);
      return true;
    }
    case ShapeType::Sphere: {
      const VecOf<D> m = origin - body.position;
      const double b = m.dot(direction), c = m.squaredNorm() - body.shape.radius * body.shape.radius;
      if (c <= 0.0) return false;  // inside
      const double discriminant = b * b - c;
      if (discriminant < 0.0 || b > 0.0) return false;
      t = -b - std::sqrt(discriminant);
      normal = (m + t * direction).normalized();
      return true;
    }
    case ShapeType::Plane: {
      const VecOf<D> n = body.arm(body.shape.normal);
      const double height = (origin - body.position).dot(n), closing = -direction.dot(n);
      if (height <= 0.0 || closing <= 0.0) return false;
      t = height / closing;
      normal = n;
      return true;
    }
    case ShapeType::Chain:
      if constexpr (D == 2) {
        // Each segment from the air side: the ray's height above the segment's line,
        // h = (o - a) . n >= 0, falls at -d . n > 0 per unit of t, so t = h / (-d . n);
        // the hit counts where it lands between the segment's ends.
        const SegmentChain& chain = *body.shape.chain;
        const VecOf<D> o = body.localPoint(origin);
        const VecOf<D> d = Space<D>::inverseRotate(body.rotation, direction);
        bool hit = false;
        for (int k = 0; k < chain.segmentCount(); ++k) {
          const VecOf<D>& a = chain.segmentStart(k);
          const VecOf<D>& n = chain.normals[size_t(k)];
          const double height = (o - a).dot(n), closing = -d.dot(n);
          if (height < 0.0 || closing <= 0.0) continue;
          const double along = height / closing;
          if (hit && along >= t) continue;
          const VecOf<D> e = chain.segmentEnd(k) - a;
          const double u = (o + along * d - a).dot(e) / e.squaredNorm();
          if (u < 0.0 || u > 1.0) continue;
          hit = true;
          t = along;
          normal = body.arm(n);
        }
        return hit;
      }
      return false;
    case ShapeType::Capsule:
    case ShapeType::Point: return false;
  }
  return false;
}

}  // namespace

template <int D>
std::optional<RayHit<D>> rayCast(std::span<const Body<D>> bodies, const VecOf<D>& origin, const VecOf<D>& direction,
                                 double maxDistance, int ignore, bool staticOnly) {
  std::optional<RayHit<D>> best;
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Body<D>& body = bodies[i];
    if (int(i) == ignore || !body.collides || (staticOnly && !body.isStatic())) continue;
    double t = 0.0;
    VecOf<D> normal;
    if (!hitBody(body, origin, direction, t, normal) || t > maxDistance) continue;
    if (!best || t < best->distance) best = RayHit<D>{int(i), t, VecOf<D>(origin + t * direction), normal};
  }
  return best;
}

template std::optional<RayHit<2>> rayCast<2>(std::span<const Body<2>>, const VecOf<2>&, const VecOf<2>&, double, int, bool);
template std::optional<RayHit<3>> rayCast<3>(std::span<const Body<3>>, const VecOf<3>&, const VecOf<3>&, double, int, bool);

}  // namespace tether
