#include "physics/scene/ChainGenerator.h"

namespace tether {

namespace {

constexpr int maxLinks = 1'000'000;

template <typename Vec>
nlohmann::json toJson(const Vec& v) {
  nlohmann::json array = nlohmann::json::array();
  for (int k = 0; k < v.size(); ++k) array.push_back(v[k]);
  return array;
}

// The template object at key, checked not to set the fields the generator sets.
nlohmann::json templateObject(JsonFields& generator, const std::string& key,
                              std::initializer_list<const char*> generatorFields) {
  const JsonFields fields = generator.object(key);  // throws unless an object
  nlohmann::json copy = *generator.find(key);
  for (const char* field : generatorFields) {
    if (copy.contains(field)) {
      throw SceneError(fields.file(), fields.fieldPath(field),
                       "is set by the chain generator; remove it from the template");
    }
  }
  return copy;
}

}  // namespace

template <int D>
void expandChain(JsonFields& generator, GeneratedItems& out) {
  const std::optional<int> countField = generator.integer("count", 1);
  if (!countField) generator.fail("count", "missing; expected the number of links (a whole number >= 1)");
  const int count = *countField;
  if (count > maxLinks) {
    generator.failValue("count", "at most " + std::to_string(maxLinks) + " links", count);
  }
  const std::string prefix = generator.string("prefix").value_or("link");
  const std::optional<std::string> from = generator.string("from");
  const std::optional<std::string> to = generator.string("to");
  if (from) out.endBodies.push_back({*from, generator.fieldPath("from")});
  if (to) out.endBodies.push_back({*to, generator.fieldPath("to")});
  auto requireVector = [&](const char* key) {
    auto v = generator.vector<D>(key);
    if (!v) generator.fail(key, "missing; expected an array of " + std::to_string(D) + " numbers");
    return *v;
  };
  const auto firstPosition = requireVector("first_position");
  const auto spacing = requireVector("spacing");
  const auto fromAnchor = generator.vector<D>("from_anchor");
  const auto toAnchor = generator.vector<D>("to_anchor");
  const nlohmann::json bodyTemplate = templateObject(generator, "body", {"name", "position"});
  nlohmann::json jointTemplate = templateObject(generator, "joint", {"name", "a", "b"});
  std::string jointPrefix = "joint";
  if (jointTemplate.contains("prefix")) {
    const auto& p = jointTemplate["prefix"];
    if (!p.is_string() || p.get<std::string>().empty()) {
      generator.failValue("joint.prefix", "a non-empty string", p);
    }
    jointPrefix = p.get<std::string>();
    jointTemplate.erase("prefix");
  }
  generator.rejectUnknownFields();

  const std::string bodyPath = generator.fieldPath("body");
  const std::string jointPath = generator.fieldPath("joint");
  auto linkName = [&](int i) { return prefix + std::to_string(i); };

  for (int i = 1; i <= count; ++i) {
    nlohmann::json body = bodyTemplate;
    body["name"] = linkName(i);
    body["position"] = toJson(firstPosition + double(i - 1) * spacing);
    out.bodies.push_back({std::move(body), bodyPath});
  }

  int jointNumber = 0;
  auto addJoint = [&](const std::string& a, const std::string& b, bool fromEnd, bool toEnd) {
    nlohmann::json joint = jointTemplate;
    joint["name"] = jointPrefix + std::to_string(++jointNumber);
    joint["a"] = a;
    joint["b"] = b;
    if (fromEnd && fromAnchor) joint["anchor_a"] = toJson(*fromAnchor);
    if (toEnd && toAnchor) joint["anchor_b"] = toJson(*toAnchor);
    out.constraints.push_back({std::move(joint), jointPath});
  };
  if (from) addJoint(*from, linkName(1), true, false);
  for (int i = 1; i < count; ++i) addJoint(linkName(i), linkName(i + 1), false, false);
  if (to) addJoint(linkName(count), *to, false, true);
}

template void expandChain<2>(JsonFields&, GeneratedItems&);
template void expandChain<3>(JsonFields&, GeneratedItems&);

}  // namespace tether
