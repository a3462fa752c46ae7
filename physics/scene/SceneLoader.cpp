#include "physics/scene/SceneLoader.h"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <unordered_set>

#include "physics/constraints/BallSocketConstraint.h"
#include "physics/constraints/DistanceConstraint.h"
#include "physics/constraints/HingeConstraint.h"
#include "physics/constraints/OrientationConstraint.h"
#include "physics/constraints/PrismaticConstraint.h"
#include "physics/constraints/RopeConstraint.h"
#include "physics/constraints/SpringConstraint.h"
#include "physics/constraints/WeldConstraint.h"
#include "physics/demos/NinjaRope.h"
#include "physics/scene/ChainGenerator.h"
#include "physics/scene/JsonFields.h"
#include "physics/scene/JsonPrescan.h"
#include "physics/solvers/SolverFactory.h"
#include "physics/terrain/Terrain.h"

namespace tether {

namespace {

using nlohmann::json;

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// nlohmann's message without its prefixes: "[json.exception.parse_error.101] parse error
// at line L, column C: syntax error while parsing value - invalid literal; last read:
// '[0, N'" becomes "syntax error while parsing value - ...". (The position is reported
// separately, as the field.)
std::string jsonErrorReason(const json::exception& e) {
  std::string reason = e.what();
  const auto bracket = reason.find("] ");
  if (bracket != std::string::npos) reason = reason.substr(bracket + 2);
  const auto column = reason.find("column ");
  if (column != std::string::npos) {
    const auto colon = reason.find(": ", column);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
  }
  return reason;
}

const std::vector<std::string>& constraintTypes() {
  static const std::vector<std::string> types = {"distance", "rope", "ball_socket", "hinge", "weld",
                                                 "spring", "orientation", "prismatic"};
  return types;
}

// A unit vector along v, computed so that neither huge nor tiny components overflow or
// underflow (v is scaled by its largest component first); nullopt when v is 0.
template <class Vector>
std::optional<Vector> unitDirection(const Vector& v) {
  const double largest = v.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return std::nullopt;
  // Components of everyday size are normalised as they are (the same bits as always).
  const Vector scaled = largest > 1e100 || largest < 1e-100 ? Vector(v / largest) : v;
  return Vector(scaled / scaled.norm());
}

template <int D>
class SceneBuilder {
 public:
  using S = Space<D>;
  using Vec = typename S::Vec;

  SceneBuilder(JsonFields& root, const ImageResolver& images) : root_(root), images_(images) {}

  World<D> build() {
    World<D> world(readSettings());
    GeneratedItems generated;
    readGenerators(generated);
    if (root_.find("terrain")) addTerrain(world);

    const json& bodies = root_.require("bodies", "an array of bodies [...]");
    if (!bodies.is_array()) root_.failValue("bodies", "an array of bodies [...]", bodies);
    for (size_t i = 0; i < bodies.size(); ++i) {
      addBody(world, bodies[i], "bodies[" + std::to_string(i) + "]");
    }
    for (const GeneratedItem& item : generated.bodies) addBody(world, item.value, item.path);
    for (const GeneratedItem& end : generated.endBodies) {
      if (world.findBody(end.value.get<std::string>()) < 0) {
        throw SceneError(file(), end.path, "expected the name of a body in this scene, got " + describeJson(end.value));
      }
    }

    if (const json* constraints = root_.find("constraints")) {
      if (!constraints->is_array()) {
        root_.failValue("constraints", "an array of constraints [...]", *constraints);
      }
      for (size_t i = 0; i < constraints->size(); ++i) {
        addConstraint(world, (*constraints)[i], "constraints[" + std::to_string(i) + "]",
                      std::to_string(i + 1));
      }
    }
    for (const GeneratedItem& item : generated.constraints) {
      addConstraint(world, item.value, item.path, "");
    }
    if (root_.find("ninja_rope")) addNinjaRope(world);
    return world;
  }

 private:
  const std::string& file() const { return root_.file(); }

  WorldSettings<D> readSettings() {
    WorldSettings<D> settings;
    settings.gravity = root_.vector<D>("gravity").value_or(Vec(-9.81 * Vec::Unit(1)));
    settings.dt = root_.positive("dt").value_or(1.0 / 60.0);
    settings.contacts = root_.boolean("contacts").value_or(false);
    if (const json* solverValue = root_.find("solver")) {
      JsonFields solver(*solverValue, file(), "solver");
      SolverSettings& s = settings.solver;
      if (auto type = solver.string("type")) {
        if (!makeSolver<D>(*type)) {
          solver.failValue("type", "one of " + joined(availableSolvers()), *type);
        }
        s.type = *type;
      }
      // Limits a step can run in a reasonable time (SolverSettings.h).
      s.iterations = solver.integer("iterations", 1, maxIterations).value_or(s.iterations);
      s.substeps = solver.integer("substeps", 1, maxSubsteps).value_or(s.substeps);
      s.beta = solver.inRange("beta", 0.0, 1.0).value_or(s.beta);
      s.slop = solver.nonNegative("slop").value_or(s.slop);
      s.warmStart = solver.boolean("warm_start").value_or(s.warmStart);
      if (auto stabilisation = solver.string("stabilisation")) {
        const auto choice = choiceNamed(*stabilisation, stabilisationNames);
        if (!choice) solver.failValue("stabilisation", listOfNames(stabilisationNames), *stabilisation);
        s.stabilisation = *choice;
      }
      s.positionIterations = solver.integer("position_iterations", 0, maxPositionIterations).value_or(s.positionIterations);
      s.accumulate = solver.boolean("accumulate").value_or(s.accumulate);
      s.projectPositions = solver.boolean("project_positions").value_or(s.projectPositions);
      if (auto order = solver.string("order")) {
        const auto choice = choiceNamed(*order, rowOrderNames);
        if (!choice) solver.failValue("order", listOfNames(rowOrderNames), *order);
        s.order = *choice;
      }
      s.seed = unsigned(solver.integer("seed", 0).value_or(int(s.seed)));
      s.relaxation = solver.inRange("relaxation", 0.0, 2.0).value_or(s.relaxation);
      s.hertz = solver.positive("hertz").value_or(s.hertz);
      s.dampingRatio = solver.nonNegative("damping_ratio").value_or(s.dampingRatio);
      s.compliance = solver.nonNegative("compliance").value_or(s.compliance);
      s.avbdAlpha = solver.inRange("avbd_alpha", 0.0, 1.0).value_or(s.avbdAlpha);
      s.avbdBeta = solver.nonNegative("avbd_beta").value_or(s.avbdBeta);
      s.avbdGamma = solver.inRange("avbd_gamma", 0.0, 1.0).value_or(s.avbdGamma);
      solver.rejectUnknownFields();
    }
    return settings;
  }

  void readGenerators(GeneratedItems& generated) {
    const json* generators = root_.find("generators");
    if (!generators) return;
    if (!generators->is_array()) {
      root_.failValue("generators", "an array of generators [...]", *generators);
    }
    for (size_t i = 0; i < generators->size(); ++i) {
      JsonFields generator((*generators)[i], file(), "generators[" + std::to_string(i) + "]");
      const std::string type = generator.string("type").value_or("");
      if (type != "chain") generator.failExpected("type", "\"chain\"");
      expandChain<D>(generator, generated);
    }
  }

  Shape<D> readShape(JsonFields& body) {
    JsonFields shape = body.object("shape");
    const std::string type = shape.string("type").value_or("");
    Shape<D> result;
    // Sizes a double can square and cube and invert (a radius of 1e-320 has no area).
    constexpr double smallest = 1e-9, largest = 1e9;
    const std::string sizeRange = "from 1e-09 to 1e+09 (metres)";
    auto requirePositive = [&](const char* key) {
      auto x = shape.inRange(key, smallest, largest);
      if (!x) shape.fail(key, "missing; expected a size " + sizeRange);
      return *x;
    };
    if (type == "box") {
      auto halfExtents = shape.positiveVector<D>("half_extents");
      if (!halfExtents) {
        shape.fail("half_extents", "missing; expected " + std::to_string(D) + " positive numbers");
      }
      if (!(halfExtents->array() >= smallest).all() || !(halfExtents->array() <= largest).all()) {
        shape.failValue("half_extents", std::to_string(D) + " sizes " + sizeRange, *shape.find("half_extents"));
      }
      result = Shape<D>::box(*halfExtents);
    } else if (type == "sphere" || type == "circle") {
      result = Shape<D>::sphere(requirePositive("radius"));
    } else if (type == "capsule") {
      const double radius = requirePositive("radius");
      result = Shape<D>::capsule(radius, requirePositive("half_length"));
    } else if (type == "point") {
      result = Shape<D>::point();
    } else if (type == "plane") {
      const auto normal = unitDirection(shape.vector<D>("normal").value_or(Vec(Vec::UnitY())));
      if (!normal) shape.fail("normal", "a direction: " + std::to_string(D) + " numbers, not all 0");
      result = Shape<D>::plane(*normal);
    } else {
      shape.failExpected("type", "one of box, sphere, circle, capsule, point, plane");
    }
    shape.rejectUnknownFields();
    return result;
  }

  // Exactly one of mass, inverse_mass, density or "static": true.
  void readMass(JsonFields& fields, Body<D>& body) {
    const bool isStatic = fields.boolean("static").value_or(false);
    const auto mass = fields.positive("mass");
    const auto inverseMass = fields.nonNegative("inverse_mass");
    const auto density = fields.positive("density");
    const int given = int(isStatic) + int(mass.has_value()) + int(inverseMass.has_value()) +
                      int(density.has_value());
    if (given != 1) {
      fields.rejectUnknownFields();  // a misspelt "inverse_mas" explains a missing mass best
      fields.fail("", given == 0 ? "no mass: expected one of mass, inverse_mass, density or \"static\": true"
                                 : "expected exactly one of mass, inverse_mass, density or \"static\": true");
    }
    if (isStatic) {
      body.makeStatic();
      return;
    }
    const char* key = mass ? "mass" : inverseMass ? "inverse_mass" : "density";
    double bodyMass = 0.0;
    if (mass) {
      bodyMass = *mass;
    } else if (inverseMass) {
      if (*inverseMass == 0.0) {  // 0 is static, as in the tutorial
        body.makeStatic();
        return;
      }
      bodyMass = 1.0 / *inverseMass;
    } else {
      const double measure = shapeMeasure(body.shape);
      if (measure <= 0.0) {
        fields.fail("density", "a point has no size, so density gives no mass; give mass instead");
      }
      bodyMass = *density * measure;
    }
    body.setMass(bodyMass);
    // Extreme values (a mass of 1e-320, a density of 1e308) must not turn into an
    // infinite inverse mass or a silently static body.
    if (!std::isfinite(bodyMass) || !std::isfinite(body.inverseMass) || body.inverseMass == 0.0 ||
        !S::allFinite(body.inverseInertiaLocal)) {
      fields.failValue(key, "a mass (and inertia) a double can hold and invert", *fields.find(key));
    }
  }

  void addBody(World<D>& world, const json& value, const std::string& path) {
    JsonFields fields(value, file(), path);
    Body<D> body;
    auto name = fields.string("name");
    if (!name) fields.fail("name", "missing; expected a unique name");
    body.name = *name;
    if (world.findBody(body.name) >= 0) {
      fields.failValue("name", "a name no other body has", body.name);
    }
    body.shape = readShape(fields);
    auto position = fields.vector<D>("position");
    if (!position) fields.fail("position", "missing; expected " + std::to_string(D) + " numbers");
    body.position = *position;
    body.rotation = readOrientation(fields);
    body.linearVelocity = fields.vector<D>("linear_velocity").value_or(S::zeroVec());
    body.angularVelocity = readAngular(fields, "angular_velocity");
    body.linearDamping = fields.nonNegative("linear_damping").value_or(0.0);
    body.angularDamping = fields.nonNegative("angular_damping").value_or(0.0);
    body.friction = fields.nonNegative("friction").value_or(body.friction);
    body.restitution = fields.inRange("restitution", 0.0, 1.0).value_or(body.restitution);
    body.collides = fields.boolean("collides").value_or(body.collides);
    readMass(fields, body);  // after rotation: the world inertia depends on it
    if (body.shape.type == ShapeType::Plane && !body.isStatic()) {
      fields.fail("shape", "a plane is unbounded static ground; expected \"static\": true");
    }
    fields.rejectUnknownFields();
    world.addBody(std::move(body));
  }

  // 2D: an angle in radians; 3D: a quaternion [w, x, y, z] (normalised here).
  typename S::Rotation readOrientation(JsonFields& fields) {
    const json* value = fields.find("orientation");
    if (!value) return S::identity();
    if constexpr (D == 2) {
      return *fields.number("orientation");
    } else {
      const std::string expected = "a quaternion [w, x, y, z] of 4 finite numbers, not all 0";
      if (!value->is_array() || value->size() != 4) fields.failValue("orientation", expected, *value);
      double q[4];
      for (int k = 0; k < 4; ++k) {
        if (!(*value)[size_t(k)].is_number()) fields.failValue("orientation", expected, *value);
        q[k] = (*value)[size_t(k)].template get<double>();
        if (!std::isfinite(q[k])) fields.failValue("orientation", expected, *value);
      }
      const auto unit = unitDirection(Eigen::Vector4d(q[0], q[1], q[2], q[3]));
      if (!unit) fields.failValue("orientation", expected, *value);
      return Eigen::Quaterniond((*unit)[0], (*unit)[1], (*unit)[2], (*unit)[3]);
    }
  }

  // 2D: a number (about z); 3D: a vector.
  typename S::Angular readAngular(JsonFields& fields, const char* key) {
    if constexpr (D == 2) {
      return fields.number(key).value_or(0.0);
    } else {
      return fields.vector<3>(key).value_or(S::zeroAngular());
    }
  }

  int bodyIndex(World<D>& world, JsonFields& fields, const char* key) {
    auto name = fields.string(key);
    if (!name) fields.fail(key, "missing; expected the name of a body");
    const int index = world.findBody(*name);
    if (index < 0) fields.failValue(key, "the name of a body in this scene", *name);
    return index;
  }

  // An unnamed constraint is called its type followed by defaultSuffix ("rope3").
  void addConstraint(World<D>& world, const json& value, const std::string& path,
                     const std::string& defaultSuffix) {
    JsonFields fields(value, file(), path);
    const std::string type = fields.string("type").value_or("");
    if (std::find(constraintTypes().begin(), constraintTypes().end(), type) == constraintTypes().end()) {
      fields.failExpected("type", "one of " + joined(constraintTypes()));
    }
    const std::string name = fields.string("name").value_or(type + defaultSuffix);
    if (!constraintNames_.insert(name).second) {
      fields.failValue("name", "a name no other constraint has", name);
    }
    const int a = bodyIndex(world, fields, "a");
    const int b = bodyIndex(world, fields, "b");
    if (a == b) fields.fail("b", "must be a different body from a");
    const Body<D>& bodyA = world.bodies()[a];
    const Body<D>& bodyB = world.bodies()[b];
    if (bodyA.isStatic() && bodyB.isStatic()) {
      fields.fail("", "joins two static bodies ('" + bodyA.name + "', '" + bodyB.name +
                          "'): nothing can move");
    }
    const bool collideConnected = fields.boolean("collide_connected").value_or(false);

    // Joints that hold a point: without pivot or anchors, hinge, weld and prismatic
    // joints hold B's centre (a ball-and-socket, as in the tutorial, both centres).
    const bool takesPivot = type == "ball_socket" || type == "hinge" || type == "weld" || type == "prismatic";
    Vec anchorA = S::zeroVec(), anchorB = S::zeroVec();
    if (type != "ball_socket" && takesPivot && !fields.has("anchor_a") && !fields.has("anchor_b")) {
      anchorA = S::rotate(inverse(bodyA.rotation), bodyB.position - bodyA.position);
    }
    if (type == "orientation" && (fields.has("anchor_a") || fields.has("anchor_b"))) {
      fields.fail(fields.has("anchor_a") ? "anchor_a" : "anchor_b", "an orientation constraint has no anchors");
    }
    if (auto pivot = fields.vector<D>("pivot")) {
      if (!takesPivot) fields.fail("pivot", "only ball_socket, hinge, weld and prismatic take a pivot");
      if (fields.has("anchor_a") || fields.has("anchor_b")) {
        fields.fail("pivot", "give either pivot or anchor_a / anchor_b, not both");
      }
      // Local anchors that put both anchor points on the world pivot.
      anchorA = S::rotate(inverse(bodyA.rotation), *pivot - bodyA.position);
      anchorB = S::rotate(inverse(bodyB.rotation), *pivot - bodyB.position);
    } else {
      anchorA = fields.vector<D>("anchor_a").value_or(anchorA);
      anchorB = fields.vector<D>("anchor_b").value_or(anchorB);
    }
    const double initialLength = (bodyB.worldPoint(anchorB) - bodyA.worldPoint(anchorA)).norm();
    auto lengthField = [&](const char* key) {
      auto length = fields.positive(key);
      if (!length && !(initialLength > 0.0)) {
        fields.fail(key, "missing, and the anchors start at the same point; expected a positive length");
      }
      return length.value_or(initialLength);
    };

    std::unique_ptr<Constraint<D>> constraint;
    if (type == "distance") {
      constraint = std::make_unique<DistanceConstraint<D>>(name, a, b, anchorA, anchorB,
                                                           lengthField("length"));
    } else if (type == "rope") {
      constraint = std::make_unique<RopeConstraint<D>>(name, a, b, anchorA, anchorB,
                                                       lengthField("max_length"));
    } else if (type == "spring") {
      // hertz (+ damping_ratio), or stiffness (+ damping): exactly one of hertz, stiffness.
      typename SpringConstraint<D>::Stiffness stiffness;
      const auto hertz = fields.positive("hertz");
      const auto k = fields.positive("stiffness");
      if (hertz.has_value() == k.has_value()) {
        fields.fail(hertz ? "stiffness" : "hertz",
                    hertz ? "give hertz or stiffness, not both"
                          : "missing; expected the spring's frequency (hertz, a positive number) or its stiffness (N/m)");
      }
      if (hertz) {
        stiffness.hertz = *hertz;
        stiffness.dampingRatio = fields.nonNegative("damping_ratio").value_or(0.0);
        if (fields.has("damping")) fields.fail("damping", "with hertz, give damping_ratio (damping goes with stiffness)");
      } else {
        stiffness.stiffness = *k;
        stiffness.damping = fields.nonNegative("damping").value_or(0.0);
        if (fields.has("damping_ratio")) fields.fail("damping_ratio", "with stiffness, give damping in N s/m");
      }
      constraint = std::make_unique<SpringConstraint<D>>(name, a, b, anchorA, anchorB, lengthField("length"), stiffness);
    } else if (type == "hinge") {
      if (D == 2 && fields.has("axis")) fields.fail("axis", "a 2D hinge turns about z; give no axis");
      const Vec axis = readAxis(fields, "axis", Vec(Vec::Unit(D - 1)), D == 3);
      const Vec axisA = S::rotate(inverse(bodyA.rotation), axis);
      constraint = std::make_unique<HingeConstraint<D>>(name, world.bodies(), a, b, anchorA, anchorB, axisA,
                                                        readDrive(fields, "angle", "torque"));
    } else if (type == "prismatic") {
      const Vec axis = readAxis(fields, "axis", Vec(Vec::Unit(1)), true);
      const Vec axisA = S::rotate(inverse(bodyA.rotation), axis);
      constraint = std::make_unique<PrismaticConstraint<D>>(name, world.bodies(), a, b, anchorA, anchorB, axisA,
                                                            readDrive(fields, "translation", "force"));
    } else if (type == "weld") {
      constraint = std::make_unique<WeldConstraint<D>>(name, world.bodies(), a, b, anchorA, anchorB);
    } else if (type == "orientation") {
      const double hertz = fields.nonNegative("hertz").value_or(0.0);
      constraint = std::make_unique<OrientationConstraint<D>>(name, world.bodies(), a, b, hertz,
                                                              fields.nonNegative("damping_ratio").value_or(0.0));
    } else {
      constraint = std::make_unique<BallSocketConstraint<D>>(name, a, b, anchorA, anchorB);
    }
    constraint->setCollideConnected(collideConnected);
    // Breakable (BreakLimit.h): break_force in N on the force rows, break_torque in N m on
    // the torque rows; either or both, each a positive number (none: never breaks).
    BreakLimit limit;
    limit.force = fields.positive("break_force").value_or(limit.force);
    limit.torque = fields.positive("break_torque").value_or(limit.torque);
    constraint->setBreakLimit(limit);
    fields.rejectUnknownFields();
    world.addConstraint(std::move(constraint));
  }

  // A world direction (normalised). Required where there is no sensible default.
  Vec readAxis(JsonFields& fields, const char* key, const Vec& fallback, bool wanted) {
    const auto axis = fields.vector<D>(key);
    if (!axis) {
      if (wanted && D == 3) fields.fail(key, "missing; expected a direction of 3 numbers");
      return fallback;
    }
    const auto unit = unitDirection(*axis);
    if (!unit) fields.failValue(key, "a direction: numbers not all 0", *fields.find(key));
    return *unit;
  }

  // lower_<what> / upper_<what> (both or neither, lower <= upper), motor_speed and
  // max_motor_<load> (the motor is on when max_motor_<load> is given).
  AxisDrive<D> readDrive(JsonFields& fields, const std::string& what, const std::string& load) {
    AxisDrive<D> drive;
    const std::string lowerKey = "lower_" + what, upperKey = "upper_" + what;
    const auto lower = fields.number(lowerKey.c_str());
    const auto upper = fields.number(upperKey.c_str());
    if (lower.has_value() != upper.has_value()) {
      fields.fail(lower ? upperKey.c_str() : lowerKey.c_str(), "missing; limits come as a pair " + lowerKey + " <= " + upperKey);
    }
    if (lower) {
      if (*lower > *upper) fields.fail(upperKey.c_str(), "must be at least " + lowerKey);
      drive.limited = true;
      drive.lower = *lower;
      drive.upper = *upper;
    }
    const std::string maxKey = "max_motor_" + load;
    const auto speed = fields.number("motor_speed");
    const auto maxLoad = fields.nonNegative(maxKey.c_str());
    if (speed && !maxLoad) fields.fail(maxKey.c_str(), "missing; a motor needs a maximum " + load + " (non-negative)");
    if (maxLoad) {
      drive.motor = true;
      drive.speed = speed.value_or(0.0);
      drive.maxForce = *maxLoad;
    }
    return drive;
  }

  // The largest level image, in pixels along each side.
  static constexpr int maxTerrainSide = 4096;

  // "terrain" (2D): a level image whose opaque pixels are solid ground, traced into the
  // outline of one static body (Terrain.h). The image is read by the caller's resolver.
  void addTerrain(World<D>& world) {
    if constexpr (D == 3) {
      root_.fail("terrain", "the terrain is 2D only (a level image traced into an outline); this scene has dimension 3");
    } else {
      JsonFields fields = root_.object("terrain");
      const auto image = fields.string("image");
      if (!image) fields.fail("image", "missing; expected the level's PNG file, relative to the scene file");
      const auto cellSize = fields.positive("cell_size");
      if (!cellSize) fields.fail("cell_size", "missing; expected the width of a pixel in metres (a positive number)");
      const Vec origin = fields.vector<2>("origin").value_or(Vec::Zero());
      TerrainSettings settings;
      settings.name = fields.string("name").value_or(settings.name);
      settings.friction = fields.nonNegative("friction").value_or(settings.friction);
      settings.restitution = fields.inRange("restitution", 0.0, 1.0).value_or(settings.restitution);
      settings.simplifyTolerance = fields.nonNegative("simplify").value_or(-1.0);
      fields.rejectUnknownFields();
      const std::string quoted = "\"" + *image + "\"";
      if (!images_) fields.fail("image", "expected a PNG image, got " + quoted + ": this program reads no images");
      TerrainBitmap bitmap;
      try {
        bitmap = images_(*image);
      } catch (const ImageUnavailable& e) {
        fields.fail("image", "expected a PNG image (opaque pixels are ground), got " + quoted + ": " + e.what());
      }
      if (bitmap.width < 1 || bitmap.height < 1 || bitmap.width > maxTerrainSide || bitmap.height > maxTerrainSide) {
        fields.fail("image", "expected an image of 1 to " + std::to_string(maxTerrainSide) + " pixels a side, got " + quoted +
                                 " of " + std::to_string(bitmap.width) + " x " + std::to_string(bitmap.height));
      }
      const long solid = bitmap.solidCount();
      if (solid == 0) fields.fail("image", "expected opaque pixels for the ground, got " + quoted + " with none");
      if (solid == long(bitmap.width) * long(bitmap.height)) {
        fields.fail("image", "expected transparent pixels for the air, got " + quoted + " with every pixel opaque");
      }
      bitmap.cellSize = *cellSize;
      bitmap.origin = origin;
      world.addController(std::make_unique<Terrain>(world, std::move(bitmap), settings));
    }
  }

  // "ninja_rope": the worm, the rope's limits, and a timeline of actions (NinjaRope.h).
  void addNinjaRope(World<D>& world) {
    if constexpr (D == 3) {
      root_.fail("ninja_rope", "the ninja rope is a 2D demo; this scene has dimension 3");
    } else {
      JsonFields rope = root_.object("ninja_rope");
      NinjaRopeSettings settings;
      const auto worm = rope.string("worm");
      if (!worm) rope.fail("worm", "missing; expected the name of the body that fires the rope");
      const int wormIndex = world.findBody(*worm);
      if (wormIndex < 0) rope.failValue("worm", "the name of a body in this scene", *worm);
      if (world.bodies()[size_t(wormIndex)].isStatic()) rope.failValue("worm", "a body that can move (not static)", *worm);
      settings.worm = *worm;
      settings.maxLength = rope.positive("max_length").value_or(settings.maxLength);
      settings.minLength = rope.positive("min_length").value_or(std::min(settings.minLength, settings.maxLength));
      if (settings.minLength > settings.maxLength) rope.fail("min_length", "must be at most max_length");
      settings.swingForce = rope.nonNegative("swing_force").value_or(0.0);
      if (const auto aim = rope.vector<2>("aim")) {
        if (!(aim->norm() > 0.0)) rope.failValue("aim", "a direction [x, y], not [0, 0]", *rope.find("aim"));
        settings.aim = *aim;
      }
      settings.explosionRadius = rope.positive("explosion_radius").value_or(settings.explosionRadius);
      if (const json* actions = rope.find("actions")) {
        if (!actions->is_array()) rope.failValue("actions", "an array of actions [...]", *actions);
        for (size_t i = 0; i < actions->size(); ++i) {
          JsonFields a((*actions)[i], file(), rope.fieldPath("actions") + "[" + std::to_string(i) + "]");
          settings.actions.push_back(readRopeAction(a));
          if (settings.actions.back().kind == NinjaRopeAction::Kind::Explode && !findTerrain(world)) {
            a.fail("do", "\"explode\" carves a crater in the terrain; expected a \"terrain\" in this scene");
          }
        }
        // In time order; actions at the same time keep the file's order.
        std::stable_sort(settings.actions.begin(), settings.actions.end(),
                         [](const NinjaRopeAction& x, const NinjaRopeAction& y) { return x.time < y.time; });
      }
      rope.rejectUnknownFields();
      world.addController(std::make_unique<NinjaRope>(world, std::move(settings)));
    }
  }

  static NinjaRopeAction readRopeAction(JsonFields& a) {
    NinjaRopeAction action;
    const auto time = a.nonNegative("time");
    if (!time) a.fail("time", "missing; expected seconds from the start (0 or more)");
    action.time = *time;
    const std::string what = a.string("do").value_or("");
    if (what == "fire") {
      action.kind = NinjaRopeAction::Kind::Fire;
      const auto aim = a.vector<2>("aim");
      if (!aim) a.fail("aim", "missing; expected a direction [x, y]");
      if (!(aim->norm() > 0.0)) a.failValue("aim", "a direction [x, y], not [0, 0]", *a.find("aim"));
      action.direction = *aim;
    } else if (what == "release") {
      action.kind = NinjaRopeAction::Kind::Release;
    } else if (what == "reel") {
      action.kind = NinjaRopeAction::Kind::Reel;
      const auto speed = a.number("speed");
      if (!speed) a.fail("speed", "missing; expected metres per second (negative reels in, 0 stops)");
      action.value = *speed;
    } else if (what == "swing") {
      action.kind = NinjaRopeAction::Kind::Swing;
      const auto direction = a.inRange("direction", -1.0, 1.0);
      if (!direction) a.fail("direction", "missing; expected -1 (left) to 1 (right), 0 stops");
      action.value = *direction;
    } else if (what == "explode") {
      action.kind = NinjaRopeAction::Kind::Explode;
      const auto at = a.vector<2>("at");
      if (!at) a.fail("at", "missing; expected the crater's centre [x, y]");
      const auto radius = a.positive("radius");
      if (!radius) a.fail("radius", "missing; expected the crater's radius in metres (a positive number)");
      action.direction = *at;
      action.value = *radius;
    } else {
      const json* given = a.find("do");
      a.failValue("do", "one of \"fire\", \"release\", \"reel\", \"swing\", \"explode\"", given ? *given : json());
    }
    a.rejectUnknownFields();
    return action;
  }

  static double inverse(double angle) { return -angle; }
  static Eigen::Quaterniond inverse(const Eigen::Quaterniond& q) { return q.conjugate(); }

  JsonFields& root_;
  const ImageResolver& images_;
  std::unordered_set<std::string> constraintNames_;
};

// "camera": { "center": [..], "height": h (2D) | "distance": d, "yaw": deg, "pitch": deg (3D) }
CameraHint readCamera(JsonFields& root, int dimension) {
  CameraHint camera;
  if (!root.has("camera")) return camera;
  JsonFields fields = root.object("camera");
  if (dimension == 2) {
    if (auto center = fields.vector<2>("center")) camera.center = Eigen::Vector3d(center->x(), center->y(), 0.0);
    camera.height = fields.positive("height");
  } else {
    camera.center = fields.vector<3>("center");
    camera.distance = fields.positive("distance");
    camera.yawDegrees = fields.inRange("yaw", -360.0, 360.0);
    camera.pitchDegrees = fields.inRange("pitch", -89.0, 89.0);
  }
  fields.rejectUnknownFields();
  return camera;
}

}  // namespace

Scene loadScene(std::string_view jsonText, const std::string& fileLabel, const ImageResolver& images) {
  prescanJson(jsonText, fileLabel);  // depth, numbers too large, repeated keys
  json document;
  try {
    document = json::parse(jsonText.begin(), jsonText.end());
  } catch (const json::parse_error& e) {
    throw SceneError(fileLabel, lineAndColumn(jsonText, e.byte > 0 ? e.byte - 1 : 0),
                     "invalid JSON: " + jsonErrorReason(e));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw SceneError(fileLabel, "", "invalid JSON: " + jsonErrorReason(e));
  }
  JsonFields root(document, fileLabel, "");

  SceneInfo info;
  const json* dimension = root.find("dimension");
  if (!dimension) root.fail("dimension", "missing; expected 2 or 3");
  if (!dimension->is_number_integer() || (*dimension != 2 && *dimension != 3)) {
    root.failValue("dimension", "2 or 3", *dimension);
  }
  info.dimension = dimension->get<int>();
  // Unnamed, a scene is called after its file (not the path as typed, which would make
  // its state file depend on the folder it was run from).
  info.name = root.string("name").value_or(std::filesystem::path(fileLabel).stem().string());
  if (const json* description = root.find("description")) {
    if (!description->is_string()) root.failValue("description", "a string", *description);
    info.description = description->get<std::string>();
  }
  info.duration = root.positive("duration");
  info.camera = readCamera(root, info.dimension);

  auto finish = [&](auto world) {
    root.rejectUnknownFields();
    return Scene{info, std::move(world)};
  };
  if (info.dimension == 2) {
    SceneBuilder<2> builder(root, images);
    return finish(builder.build());
  }
  SceneBuilder<3> builder(root, images);
  return finish(builder.build());
}

}  // namespace tether
