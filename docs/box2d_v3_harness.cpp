// Runs a Tether 2D scene file in Box2D v3, to compare soft step with the engine it
// follows. Not part of the build: Debian packages Box2D 2.4.1 only, and Box2D v3 is
// built from its repository. Reads bodies (static, or dynamic boxes and points with a
// mass) and ball_socket constraints (revolute joints at the pivot); no collisions, no
// sleep. Prints the largest joint anchor separation every `every` steps.
//
//   git clone https://github.com/erincatto/box2d && git -C box2d checkout 617d32ab02570930625bbcb8479f54be9bf8d045
//   cmake -S box2d -B box2d/build -DBOX2D_SAMPLES=OFF -DBOX2D_UNIT_TESTS=OFF -DCMAKE_BUILD_TYPE=Release
//   cmake --build box2d/build -j2
//   g++ -O2 -std=c++20 docs/box2d_v3_harness.cpp -Ibox2d/include -Lbox2d/build/src -lbox2d -o box2d_v3_harness
//   ./box2d_v3_harness tests/data/p4_loaded_bridge.json SUBSTEPS SECONDS EVERY
//
// tests/data/box2d_v3_p4.txt holds what it printed for P4 (SoftStepOrderTest compares).

#include <box2d/box2d.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s SCENE.json SUBSTEPS SECONDS EVERY\n", argv[0]);
    return 2;
  }
  std::ifstream file(argv[1]);
  if (!file) {
    std::fprintf(stderr, "%s: cannot open\n", argv[1]);
    return 1;
  }
  const nlohmann::json scene = nlohmann::json::parse(file);
  const int substeps = std::atoi(argv[2]);
  const double seconds = std::atof(argv[3]);
  const int every = std::atoi(argv[4]);

  b2WorldDef worldDef = b2DefaultWorldDef();
  worldDef.gravity = {float(scene["gravity"][0]), float(scene["gravity"][1])};
  worldDef.enableSleep = false;
  const b2WorldId world = b2CreateWorld(&worldDef);

  std::map<std::string, b2BodyId> bodies;
  for (const auto& body : scene["bodies"]) {
    b2BodyDef bodyDef = b2DefaultBodyDef();
    bodyDef.type = body.value("static", false) ? b2_staticBody : b2_dynamicBody;
    bodyDef.position = {float(body["position"][0]), float(body["position"][1])};
    bodyDef.rotation = b2MakeRot(float(body.value("orientation", 0.0)));
    bodyDef.enableSleep = false;
    const b2BodyId id = b2CreateBody(world, &bodyDef);
    if (bodyDef.type == b2_dynamicBody) {
      const double mass = body["mass"];
      b2ShapeDef shapeDef = b2DefaultShapeDef();
      shapeDef.filter.categoryBits = shapeDef.filter.maskBits = 0;  // no collisions
      if (body["shape"]["type"] == "box") {
        const float hx = body["shape"]["half_extents"][0], hy = body["shape"]["half_extents"][1];
        shapeDef.density = float(mass / (4.0 * hx * hy));  // inertia m (w^2 + h^2) / 12, as Tether's
        const b2Polygon box = b2MakeBox(hx, hy);
        b2CreatePolygonShape(id, &shapeDef, &box);
      } else {  // a point: a small disc, pinned at its centre where it is pinned at all
        const float radius = 0.05f;
        shapeDef.density = float(mass / (M_PI * radius * radius));
        const b2Circle disc = {{0.0f, 0.0f}, radius};
        b2CreateCircleShape(id, &shapeDef, &disc);
      }
    }
    bodies[body["name"]] = id;
  }

  struct Joint {
    b2BodyId a, b;
    b2Vec2 anchorA, anchorB;  // body-local
  };
  std::vector<Joint> joints;
  for (const auto& constraint : scene["constraints"]) {
    if (constraint["type"] != "ball_socket") {
      std::fprintf(stderr, "%s: constraint %s: only ball_socket is read\n", argv[1], std::string(constraint["name"]).c_str());
      return 1;
    }
    const b2BodyId a = bodies.at(constraint["a"]), b = bodies.at(constraint["b"]);
    const b2Vec2 pivot = {float(constraint["pivot"][0]), float(constraint["pivot"][1])};
    b2RevoluteJointDef jointDef = b2DefaultRevoluteJointDef();  // constraint hertz 60, damping ratio 2
    jointDef.base.bodyIdA = a;
    jointDef.base.bodyIdB = b;
    jointDef.base.localFrameA.p = b2Body_GetLocalPoint(a, pivot);
    jointDef.base.localFrameB.p = b2Body_GetLocalPoint(b, pivot);
    b2CreateRevoluteJoint(world, &jointDef);
    joints.push_back({a, b, jointDef.base.localFrameA.p, jointDef.base.localFrameB.p});
  }

  const double dt = scene["dt"];
  const int steps = int(std::lround(seconds / dt));
  for (int step = 1; step <= steps; ++step) {
    b2World_Step(world, float(dt), substeps);
    if (step % every != 0) continue;
    double largest = 0.0;
    for (const Joint& joint : joints) {
      const b2Vec2 pa = b2Body_GetWorldPoint(joint.a, joint.anchorA), pb = b2Body_GetWorldPoint(joint.b, joint.anchorB);
      largest = std::max(largest, double(std::hypot(pa.x - pb.x, pa.y - pb.y)));
    }
    std::printf("%.7f%c", largest, step + every > steps ? '\n' : ' ');
  }
  b2DestroyWorld(world);
}
