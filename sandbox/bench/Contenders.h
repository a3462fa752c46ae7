#pragma once
// Who the bench measures (Tether's solvers and the peer engines) and the sweep of
// effort each is run at.
//
// A contender is one engine with one solver. Tether's solvers are named as on the
// command line (gauss-seidel, direct, ...); gauss-seidel-colour and soft-step-colour
// sweep in the colour order (RowColouring.h; soft step then sweeps as Box2D v3 does);
// the peers as
//   box2d             Box2D 2.4.1, sequential impulse with velocity and position iterations
//   bullet-si         Bullet 3.24, btSequentialImpulseConstraintSolver
//   bullet-mlcp       Bullet 3.24, btMLCPSolver with btDantzigSolver (a direct LCP solve)
//   bullet-multibody  Bullet 3.24, btMultiBody (Featherstone, reduced coordinates)
// Peers are compiled in when their Debian packages were installed at configure time.

#include <string>
#include <vector>

namespace tether::sandbox {

struct Contender {
  std::string id;      // on the command line (--solvers) and in the CSV
  std::string engine;  // "tether", "box2d 2.4.1", "bullet 3.24"
  std::string solver;  // the engine's solver
  bool peer = false;
  std::string order;   // Tether's Gauss-Seidel and soft step: the sweep order ("": the scene's)
};

// Tether's solvers, then every peer the bench knows (built or not).
std::vector<Contender> allContenders();

// Whether a peer was compiled in; for Tether's solvers always true.
bool contenderBuilt(const Contender& contender);
// For a peer that is not built: which Debian package brings it.
std::string missingPackage(const Contender& contender);

// How hard a contender works per step.
struct Effort {
  int iterations = 8;          // velocity iterations per substep (Box2D: velocity iterations)
  int substeps = 1;            // the step is split into this many substeps (peers: steps of dt / S)
  int positionIterations = 0;  // position-projection and Box2D: position iterations per substep
};

// The sweep of effort for a contender: iterations 1 to 64 and substeps 1 to 16, and the
// solver's own knob (position iterations), fewer points with quick.
std::vector<Effort> effortSweep(const Contender& contender, bool quick);

// The effort a contender runs at in the scaling runs (its everyday setting: 8 iterations,
// Box2D 8 + 3, soft step 4 substeps).
Effort everydayEffort(const Contender& contender);

// "8 it", "8 it x 4 sub", "8+3", "1 it x 4 sub + 3 pos", "4 sub".
std::string effortLabel(const Contender& contender, const Effort& effort);

}  // namespace tether::sandbox
