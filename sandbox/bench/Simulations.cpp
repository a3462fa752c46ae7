// Which engine builds a contender's simulation.

#include "sandbox/bench/BenchSimulation.h"
#include "sandbox/bench/TetherSimulation.h"

#ifdef TETHER_HAVE_BOX2D
#include "sandbox/bench/Box2DSimulation.h"
#endif
#ifdef TETHER_HAVE_BULLET
#include "sandbox/bench/BulletSimulation.h"
#endif

namespace tether::sandbox {

template <int D>
std::unique_ptr<BenchSimulation<D>> makeSimulation(const Contender& contender, const Effort& effort, World<D> fresh) {
  if (!contender.peer) return std::make_unique<TetherSimulation<D>>(std::move(fresh), contender, effort);
  if (!contenderBuilt(contender)) throw Unsupported("not built (install " + missingPackage(contender) + " and configure again)");
  if (contender.id == "box2d") {
    if constexpr (D == 3) {
      throw Unsupported("Box2D is a 2D engine");
    } else {
#ifdef TETHER_HAVE_BOX2D
      return makeBox2DSimulation(effort, fresh);
#endif
    }
  }
#ifdef TETHER_HAVE_BULLET
  return makeBulletSimulation<D>(contender, effort, fresh);
#else
  throw Unsupported("not built");
#endif
}

template std::unique_ptr<BenchSimulation<2>> makeSimulation<2>(const Contender&, const Effort&, World<2>);
template std::unique_ptr<BenchSimulation<3>> makeSimulation<3>(const Contender&, const Effort&, World<3>);

}  // namespace tether::sandbox
