#include "physics/demos/Grab.h"

namespace tether {

template <int D>
Grab<D>::Grab(World<D>& world) {
  const auto bodies = world.bodies();
  for (size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].helper && bodies[b].name == helperBodyName) helperBody_ = int(b);
  }
  if (helperBody_ >= 0) return;
  Body<D> target;  // static at the origin, unrotated: a point in its frame is a world point
  target.name = helperBodyName;
  target.collides = false;
  target.helper = true;
  target.makeStatic();
  helperBody_ = world.addBody(std::move(target));
}

// The only constraint on the helper body is the grab's; it is the last one added, so the
// search from the end finds it at once.
template <int D>
MouseConstraint<D>* Grab<D>::held(const World<D>& world) const {
  const auto constraints = world.constraints();
  for (size_t i = constraints.size(); i-- > 0;) {
    if (constraints[i]->bodyA() == helperBody_) return dynamic_cast<MouseConstraint<D>*>(constraints[i].get());
  }
  return nullptr;
}

template <int D>
const MouseConstraint<D>* Grab<D>::constraint(const World<D>& world) const {
  return held(world);
}

template <int D>
bool Grab<D>::grab(World<D>& world, int body, const Vec& worldPoint, const GrabSettings& settings) {
  release(world);
  if (body < 0 || size_t(body) >= world.bodies().size()) return false;
  const Body<D>& grabbed = world.bodies()[size_t(body)];
  if (grabbed.isStatic()) return false;
  auto mouse = std::make_unique<MouseConstraint<D>>(constraintName, helperBody_, body, worldPoint,
                                                    grabbed.localPoint(worldPoint), settings.maxForce, settings.spring);
  mouse->setUserInput(true);
  mouse->setCollideConnected(true);  // the helper body collides with nothing anyway
  world.addConstraint(std::move(mouse));
  return true;
}

template <int D>
void Grab<D>::moveTo(World<D>& world, const Vec& target) {
  if (MouseConstraint<D>* mouse = held(world)) mouse->setTarget(target);
}

template <int D>
void Grab<D>::release(World<D>& world) {
  if (const MouseConstraint<D>* mouse = held(world)) world.removeConstraint(*mouse);
}

template class Grab<2>;
template class Grab<3>;

}  // namespace tether
