// Error messages from the loader itself: the exact field path, the file label, and a
// sentence saying what was expected.

#include <gtest/gtest.h>

#include "physics/scene/SceneLoader.h"

namespace tether {
namespace {

SceneError errorFrom(const std::string& text) {
  try {
    loadScene(text, "scene.json");
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return SceneError("", "", "");
}

const char* const twoBodies = R"("bodies": [
  { "name": "pin", "shape": { "type": "point" }, "position": [0, 0], "static": true },
  { "name": "bob", "shape": { "type": "point" }, "position": [1, 0], "mass": 1 } ])";

TEST(SceneError, NamesFileFieldAndExpectation) {
  const SceneError e = errorFrom(R"({ "dimension": 2, "bodies": [
    { "name": "bob", "shape": { "type": "point" }, "position": [1, 0, 2], "mass": 1 } ] })");
  EXPECT_EQ(e.file(), "scene.json");
  EXPECT_EQ(e.field(), "bodies[0].position");
  EXPECT_STREQ(e.what(),
               "scene.json: bodies[0].position: expected an array of 2 numbers (dimension is 2), got [1,0,2]");
}

TEST(SceneError, JsonSyntaxErrorsGiveLineAndColumn) {
  const SceneError e = errorFrom("{\n  \"dimension\": 2,\n  \"bodies\": [}\n");
  EXPECT_EQ(e.field(), "line 3, column 14");
  EXPECT_NE(std::string(e.what()).find("invalid JSON"), std::string::npos);
}

TEST(SceneError, UnknownBodyNameIsNamed) {
  const SceneError e = errorFrom(std::string(R"({ "dimension": 2, )") + twoBodies +
                                 R"(, "constraints": [ { "type": "rope", "a": "pin", "b": "Bob", "max_length": 1 } ] })");
  EXPECT_EQ(e.field(), "constraints[0].b");
  EXPECT_NE(std::string(e.what()).find("\"Bob\""), std::string::npos);
}

TEST(SceneError, UnknownFieldsAreRejectedAtEveryLevel) {
  EXPECT_EQ(errorFrom(std::string(R"({ "dimension": 2, "gravty": [0, 1], )") + twoBodies + "}").field(), "gravty");
  EXPECT_EQ(errorFrom(std::string(R"({ "dimension": 2, "solver": { "iteration": 3 }, )") + twoBodies + "}").field(),
            "solver.iteration");
  EXPECT_EQ(errorFrom(R"({ "dimension": 2, "bodies": [
    { "name": "b", "shape": { "type": "point", "radius": 1 }, "position": [0, 0], "mass": 1 } ] })").field(),
            "bodies[0].shape.radius");
  EXPECT_EQ(errorFrom(std::string(R"({ "dimension": 2, )") + twoBodies +
                      R"(, "constraints": [ { "type": "rope", "a": "pin", "b": "bob", "length": 1 } ] })")
                .field(),
            "constraints[0].length");
}

TEST(SceneError, PivotOnlyForBallSocket) {
  EXPECT_EQ(errorFrom(std::string(R"({ "dimension": 2, )") + twoBodies +
                      R"(, "constraints": [ { "type": "distance", "a": "pin", "b": "bob", "pivot": [0, 0] } ] })")
                .field(),
            "constraints[0].pivot");
}

TEST(SceneError, GeneratorTemplateMayNotSetGeneratedFields) {
  const SceneError e = errorFrom(R"({ "dimension": 2, "bodies": [],
    "generators": [ { "type": "chain", "count": 2, "first_position": [0, 0], "spacing": [1, 0],
                      "body": { "name": "x", "shape": { "type": "point" }, "mass": 1 },
                      "joint": { "type": "distance" } } ] })");
  EXPECT_EQ(e.field(), "generators[0].body.name");
}

TEST(SceneError, ChainJointWithNoLengthAtCoincidentAnchors) {
  const SceneError e = errorFrom(R"({ "dimension": 2, "bodies": [],
    "generators": [ { "type": "chain", "count": 2, "first_position": [0, 0], "spacing": [0, 0],
                      "body": { "shape": { "type": "point" }, "mass": 1 },
                      "joint": { "type": "distance" } } ] })");
  EXPECT_EQ(e.field(), "generators[0].joint.length");
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

TEST(SceneError, MassesADoubleCannotInvert) {
  // The largest box a scene may have (sizes from 1e-9 to 1e9 m), so that only the mass is wrong.
  auto scene = [](const std::string& massField) {
    return R"({ "dimension": 3, "bodies": [ { "name": "b", "shape": { "type": "box", "half_extents": [1e9, 1e9, 1e9] },
               "position": [0, 0, 0], )" + massField + " } ] }";
  };
  EXPECT_EQ(errorFrom(scene(R"("mass": 1e-320)")).field(), "bodies[0].mass");
  EXPECT_EQ(errorFrom(scene(R"("density": 1e300)")).field(), "bodies[0].density");
  EXPECT_EQ(errorFrom(scene(R"("inverse_mass": 1e-320)")).field(), "bodies[0].inverse_mass");
}

// Sizes whose area, volume or inertia a double cannot hold: named at the size.
TEST(SceneError, SizesADoubleCannotSquare) {
  auto scene = [](const std::string& shape) {
    return R"({ "dimension": 2, "bodies": [ { "name": "b", "shape": )" + shape +
           R"(, "position": [0, 0], "density": 1 } ] })";
  };
  EXPECT_EQ(errorFrom(scene(R"({ "type": "circle", "radius": 1e-320 })")).field(), "bodies[0].shape.radius");
  EXPECT_EQ(errorFrom(scene(R"({ "type": "box", "half_extents": [1e200, 1] })")).field(), "bodies[0].shape.half_extents");
  EXPECT_EQ(errorFrom(scene(R"({ "type": "capsule", "radius": 1, "half_length": 1e-12 })")).field(),
            "bodies[0].shape.half_length");
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

TEST(SceneError, RepeatedKeysAreNamedWithTheirPath) {
  EXPECT_EQ(errorFrom(R"({ "dimension": 2, "bodies": [], "dimension": 3 })").field(), "dimension");
  EXPECT_EQ(errorFrom(R"({ "dimension": 2, "bodies": [
      { "name": "a", "shape": { "type": "point" }, "position": [0, 0], "mass": 1 },
      { "name": "b", "shape": { "type": "point", "type": "box" }, "position": [1, 0], "mass": 1 } ] })")
                .field(),
            "bodies[1].shape.type");
  // The same key in different objects is fine.
  EXPECT_NO_THROW(loadScene(R"({ "dimension": 2, "bodies": [
      { "name": "a", "shape": { "type": "point" }, "position": [0, 0], "mass": 1 },
      { "name": "b", "shape": { "type": "point" }, "position": [1, 0], "mass": 1 } ] })", "ok.json"));
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

TEST(SceneError, BreakLimitsArePositiveNumbers) {
  auto withLimit = [](const std::string& field) {
    return std::string(R"({ "dimension": 2, )") + twoBodies +
           R"(, "constraints": [ { "type": "distance", "a": "pin", "b": "bob", )" + field + " } ] }";
  };
  for (const char* bad : {R"("break_force": 0)", R"("break_force": -5)", R"("break_force": "strong")",
                          R"("break_torque": -1)", R"("break_torque": [1])"}) {
    const SceneError e = errorFrom(withLimit(bad));
    const std::string field = std::string(bad).find("torque") != std::string::npos ? "break_torque" : "break_force";
    EXPECT_EQ(e.field(), "constraints[0]." + field) << bad;
    EXPECT_NE(std::string(e.what()).find("scene.json"), std::string::npos) << e.what();
  }
  const SceneError zero = errorFrom(withLimit(R"("break_force": 0)"));
  EXPECT_NE(std::string(zero.what()).find("a positive number"), std::string::npos) << zero.what();
  // Given: the constraint breaks above it; both may be given.
  const Scene scene = loadScene(withLimit(R"("break_force": 12.5, "break_torque": 3)"), "ok.json");
  const auto& constraint = *std::get<World<2>>(scene.world).constraints()[0];
  EXPECT_EQ(constraint.breakLimit().force, 12.5);
  EXPECT_EQ(constraint.breakLimit().torque, 3.0);
}

}  // namespace
}  // namespace tether
