// Declarators and behaviors by name (scenarios/declarator_registry.h,
// behavior_registry.h): the scenario names them, the loader checks their
// params against each type's own schema, the runs use exactly them, and the
// old siz_t / siz_f / find_plume / reacquire_plume keys still mean the same.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "scenarios/agent_assembly.h"
#include "scenarios/behavior_registry.h"
#include "scenarios/declarator_registry.h"
#include "scenarios/scenario_digest.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/single_run.h"
#include "test_paths.h"

namespace plume::scenarios {
namespace {

using nlohmann::json;

// Declares the mean of the first `count` LCDPs once there are that many.
class FirstLcdps final : public vehicles::Declarator {
 public:
  explicit FirstLcdps(int count) : count_(count) {}
  std::string_view name() const override { return "first_lcdps"; }
  std::optional<vehicles::DeclaredPoint> evaluate(const vehicles::LcdpQueue& queue) const override {
    if (queue.size() < static_cast<std::size_t>(count_)) return std::nullopt;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (int i = 0; i < count_; ++i) sum += queue.by_time()[static_cast<std::size_t>(i)].p_m;
    return vehicles::DeclaredPoint{sum / count_, static_cast<std::uint32_t>(count_)};
  }

 private:
  int count_;
};

// Calls itself something else than it is registered as.
class Impostor final : public vehicles::Declarator {
 public:
  std::string_view name() const override { return "siz_f"; }
  std::optional<vehicles::DeclaredPoint> evaluate(const vehicles::LcdpQueue&) const override { return std::nullopt; }
};

// Find-Plume that only ever heads north at 1 m/s.
class North final : public vehicles::FindPlumeBehavior {
 public:
  void start(const Eigen::Vector2d&, double, const Eigen::AlignedBox2d&) override {}
  vehicles::Command step(const Eigen::Vector2d&, double, const Eigen::AlignedBox2d&) override {
    return {M_PI / 2, 1.0};
  }
};

void register_test_parts() {
  if (declarator_registry().contains("first_lcdps")) return;
  declarator_registry().add(
      {"first_lcdps",
       json::parse(R"({"type": "object", "additionalProperties": false,
                       "properties": {"count": {"type": "integer", "minimum": 1, "maximum": 50, "default": 3}}})"),
       [](const json& p) {
         if (p.at("count").get<int>() == 13) throw std::invalid_argument("count: expected anything but 13, found 13");
       },
       nullptr, [](const json& p) { return std::make_unique<FirstLcdps>(p.at("count").get<int>()); }});
  declarator_registry().add({"impostor", {{"type", "object"}}, nullptr, nullptr,
                             [](const json&) { return std::make_unique<Impostor>(); }});
  find_plume_registry().add({"north", {{"type", "object"}}, nullptr, nullptr,
                             [](const json&) { return std::make_unique<North>(); }});
}

std::string errors_of(const json& doc) {
  try {
    scenario_from_json(doc, "bad.json");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << doc.dump();
  return "";
}

json paper_table1() {
  std::ifstream in(testing::source_dir() / "scenarios" / "paper_table1.json");
  return json::parse(in);
}

// Same JSON with the vehicle's siz_t / siz_f keys replaced by a list.
json listed(json doc, json declarators) {
  json& v = doc["vehicles"][0];
  v.erase("siz_t");
  v.erase("siz_f");
  v["declarators"] = std::move(declarators);
  return doc;
}

RunResult run0(const Scenario& s) { return run_single(s, 0, run_seed_for(s, 0), {}); }

TEST(NamedDeclarators, PaperDeclaratorsByNameRunExactlyAsTheirKeys) {
  const json doc = paper_table1();
  const Scenario by_keys = scenario_from_json(doc, "keys");
  const Scenario by_name = scenario_from_json(
      listed(doc, json::parse(R"([{"name": "siz_t", "params": {"epsilon_m": 6.0, "lcdp_count": 6}},
                                  {"name": "siz_f"}])")),
      "names");
  EXPECT_EQ(declarator_names(by_name.vehicles[0]), (std::vector<std::string>{"siz_t", "siz_f"}));
  EXPECT_EQ(declarator_labels(by_name.vehicles[0]), declarator_labels(by_keys.vehicles[0]));
  const RunResult a = run0(by_keys);
  EXPECT_EQ(a, run0(by_name));
  ASSERT_EQ(a.vehicles[0].declarations.size(), 2u);  // the run means something: both declared
}

TEST(NamedDeclarators, OldKeysResolveToTheRegisteredTypes) {
  const Scenario s = scenario_from_json(paper_table1(), "keys");
  ASSERT_EQ(s.vehicles[0].declarators.size(), 2u);
  EXPECT_EQ(s.vehicles[0].declarators[1].name, "siz_f");
  EXPECT_EQ(s.vehicles[0].declarators[1].params, json::parse(R"({"epsilon_m": 6.0, "n_min": 6})"));
  EXPECT_FALSE(s.vehicles[0].declarators_listed);
  json doc = paper_table1();
  doc["vehicles"][0]["siz_t"]["enabled"] = false;
  EXPECT_EQ(declarator_names(scenario_from_json(doc, "one").vehicles[0]), std::vector<std::string>{"siz_f"});
}

// Results folders made before the registries keep their identity (resumable):
// db5f8882cbe88265 was the digest runs.jsonl of paper_table1.json carried
// before them; 61ea9d1dd5896304 was that scenario with results revision 3,
// 69efa70f2adcbee1 with revision 4, ad386f27551e99fe with revision 5,
// 996a6b58d49dfa63 is it with revision 6.
TEST(NamedDeclarators, OldScenarioFilesKeepTheirDigestAndJson) {
  const Scenario s = scenario_from_json(paper_table1(), "keys");
  const json j = scenario_to_json(s);
  EXPECT_FALSE(j["vehicles"][0].contains("declarators"));
  EXPECT_FALSE(j["vehicles"][0].contains("behaviors"));
  EXPECT_TRUE(j["vehicles"][0].contains("siz_t"));
  EXPECT_EQ(scenario_digest(s), "996a6b58d49dfa63");
}

TEST(NamedDeclarators, UserDeclaratorIsRunAndDeclares) {
  register_test_parts();
  const Scenario s = scenario_from_json(
      listed(paper_table1(), json::parse(R"([{"name": "siz_f"}, {"name": "first_lcdps", "params": {"count": 2}}])")),
      "mine");
  EXPECT_EQ(s.vehicles[0].declarators[1].params, json::parse(R"({"count": 2})"));
  EXPECT_EQ(declarator_labels(s.vehicles[0])[1], (std::pair<std::string, std::string>{"first_lcdps", "count = 2"}));
  const RunResult r = run0(s);
  const auto& v = r.vehicles[0];
  EXPECT_EQ(v.declarators, (std::vector<std::string>{"siz_f", "first_lcdps"}));
  ASSERT_GE(v.lcdps.size(), 2u);
  bool declared = false;
  for (const auto& d : v.declarations) {
    if (d.declarator != "first_lcdps") continue;
    declared = true;
    EXPECT_NEAR((d.p_m - (v.lcdps[0].p_m + v.lcdps[1].p_m) / 2).norm(), 0.0, 1e-9);
  }
  EXPECT_TRUE(declared);
  // The round trip keeps the list.
  EXPECT_EQ(scenario_to_json(parse_scenario(scenario_to_json(s).dump(), "again")), scenario_to_json(s));
}

// The confirmed cooperative declarator: its defaults fill in, its bounds are
// checked with the place (a careless confirm_s, core_m or key).
TEST(NamedDeclarators, TheConfirmedCooperativeDeclaratorsParametersAreFilledAndBounded) {
  const json doc = paper_table1();
  const Scenario s = scenario_from_json(listed(doc, json::parse(R"([{"name": "swarm_siz_f_confirmed"}])")), "ok");
  EXPECT_EQ(s.vehicles[0].declarators[0].params,
            json::parse(R"({"epsilon_m": 7.0, "n_min": 4, "confirm_s": 60.0, "core_m": 1.0, "core_n": 3})"));
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "swarm_siz_f_confirmed", "params": {"confirm_s": -5}}])"))),
             "bad.json: /vehicles/0/declarators/0/params/confirm_s: expected a number in [0, 1000]");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "swarm_siz_f_confirmed", "params": {"core_m": 0}}])"))),
             "/vehicles/0/declarators/0/params/core_m: expected a number in (0, 100]");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "swarm_siz_f_confirmed", "params": {"core_nn": 3}}])"))),
             "params/core_nn: unknown key \"core_nn\"; did you mean \"core_n\"?");
}

TEST(NamedDeclarators, UnknownNameSaysWhereAndSuggests) {
  const std::string e = errors_of(listed(paper_table1(), json::parse(R"([{"name": "siz_ff"}])")));
  EXPECT_HAS(e, "bad.json: /vehicles/0/declarators/0/name: expected a registered declarator (siz_t, siz_f");
  EXPECT_HAS(e, "found \"siz_ff\"; did you mean \"siz_f\"?");
}

TEST(NamedDeclarators, BadParameterIsTheDeclaratorsOwnMessage) {
  register_test_parts();
  const json doc = paper_table1();
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "siz_f", "params": {"epsilon_m": -1}}])"))),
             "bad.json: /vehicles/0/declarators/0/params/epsilon_m: expected");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "siz_f", "params": {"epsilon": 4}}])"))),
             "/vehicles/0/declarators/0/params/epsilon: unknown key \"epsilon\"; did you mean \"epsilon_m\"?");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "siz_t"}, {"name": "first_lcdps", "params": {"count": 0}}])"))),
             "/vehicles/0/declarators/1/params/count: expected");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "first_lcdps", "params": {"count": 13}}])"))),
             "/vehicles/0/declarators/0/params: count: expected anything but 13, found 13");
  EXPECT_HAS(errors_of(listed(doc, json::parse(R"([{"name": "siz_f", "params": {"enabled": false}}])"))),
             "params/enabled: unknown key");
}

TEST(NamedDeclarators, ListAndOldKeysTogetherAreRefused) {
  json doc = listed(paper_table1(), json::parse(R"([{"name": "siz_f"}])"));
  doc["vehicles"][0]["siz_t"] = {{"enabled", true}};
  EXPECT_HAS(errors_of(doc), "/vehicles/0/siz_t: expected no \"siz_t\" key beside /vehicles/0/declarators, found both");
  EXPECT_HAS(errors_of(listed(paper_table1(), json::parse(R"([{"name": "siz_f"}, {"name": "siz_f"}])"))),
             "/vehicles/0/declarators/1/name: expected each declarator once per vehicle");
  EXPECT_HAS(errors_of(listed(paper_table1(), json::array())), "/vehicles/0/declarators");
}

TEST(NamedDeclarators, ADeclaratorUnderAnotherNameIsRefused) {
  register_test_parts();
  const Scenario s = scenario_from_json(listed(paper_table1(), json::parse(R"([{"name": "impostor"}])")), "x");
  EXPECT_THROW(make_agent_parts(s.vehicles[0]), std::logic_error);
}

TEST(NamedRegistry, RefusesBadNamesTwiceTheSameAndLateRegistrations) {
  DeclaratorRegistry r("declarator");
  auto make = [](const json&) { return std::make_unique<FirstLcdps>(1); };
  EXPECT_THROW(r.add({"Bad-Name", {{"type", "object"}}, nullptr, nullptr, make}), std::invalid_argument);
  EXPECT_THROW(r.add({std::string(32, 'a'), {{"type", "object"}}, nullptr, nullptr, make}), std::invalid_argument);
  EXPECT_THROW(r.add({"nomaker", {{"type", "object"}}, nullptr, nullptr, nullptr}), std::invalid_argument);
  EXPECT_THROW(r.add({"badschema", {{"type", 12}}, nullptr, nullptr, make}), std::invalid_argument);
  r.add({"first_lcdps", {{"type", "object"}}, nullptr, nullptr, make});
  EXPECT_THROW(r.add({"first_lcdps", {{"type", "object"}}, nullptr, nullptr, make}), std::invalid_argument);
  r.seal();
  EXPECT_THROW(r.add({"later", {{"type", "object"}}, nullptr, nullptr, make}), std::logic_error);
  EXPECT_EQ(r.names(), std::vector<std::string>{"first_lcdps"});
}

TEST(NamedBehaviors, BuiltInsByNameFlyExactlyAsTheirKeys) {
  json doc = paper_table1();
  const Scenario by_keys = scenario_from_json(doc, "keys");
  json& v = doc["vehicles"][0];
  v["behaviors"] = {{"find_plume", {{"name", "zigzag"}}},
                    {"reacquire_plume", {{"name", "cloverleaf"}, {"params", v.at("reacquire_plume")}}}};
  v.erase("reacquire_plume");
  const Scenario by_name = scenario_from_json(doc, "names");
  ASSERT_TRUE(by_name.vehicles[0].find_plume && by_name.vehicles[0].reacquire_plume);
  EXPECT_EQ(run0(by_keys), run0(by_name));
  EXPECT_EQ(scenario_to_json(parse_scenario(scenario_to_json(by_name).dump(), "again")), scenario_to_json(by_name));
}

TEST(NamedBehaviors, AReplacedLayerIsTheOneFlown) {
  register_test_parts();
  json doc = paper_table1();
  doc["mission"]["t_max_s"] = 20.0;
  doc["instruments"]["threshold_per_cm3"] = 1e12;  // no detection: Find-Plume flies the whole mission
  doc["vehicles"][0]["behaviors"] = {{"find_plume", {{"name", "north"}}}};
  const Scenario s = scenario_from_json(doc, "north");
  RunOptions o;
  o.record_trace = true;
  const RunResult r = run_single(s, 0, run_seed_for(s, 0), o);
  const auto& trace = r.vehicles[0].trace;
  ASSERT_FALSE(trace.empty());
  // From home (80, -30), first toward the centre, then north at 1 m/s from
  // the first sample on (the zig-zag would leave at 70 degrees off up-flow).
  EXPECT_NEAR(trace.back().heading_rad, M_PI / 2, 0.02);
  EXPECT_NEAR(trace.back().p_m.x(), 80.0, 4.0);
  EXPECT_GT(trace.back().p_m.y(), -30.0 + 12.0);
}

TEST(NamedBehaviors, UnknownLayerOrBothSpellingsAreRefused) {
  json doc = paper_table1();
  doc["vehicles"][0]["behaviors"] = {{"find_plume", {{"name", "zigzga"}}}};
  EXPECT_HAS(errors_of(doc), "/vehicles/0/behaviors/find_plume/name: expected a registered Find-Plume behavior (zigzag");
  EXPECT_HAS(errors_of(doc), "did you mean \"zigzag\"?");
  doc["vehicles"][0]["behaviors"] = {{"reacquire_plume", {{"name", "cloverleaf"}}}};
  EXPECT_HAS(errors_of(doc), "/vehicles/0/reacquire_plume: expected no \"reacquire_plume\" key beside "
                             "/vehicles/0/behaviors/reacquire_plume, found both");
  doc["vehicles"][0].erase("reacquire_plume");
  doc["vehicles"][0]["behaviors"] = {{"reacquire_plume", {{"name", "cloverleaf"}, {"params", {{"repetitions", 0}}}}}};
  EXPECT_HAS(errors_of(doc), "/vehicles/0/behaviors/reacquire_plume/params/repetitions: expected");
}

}  // namespace
}  // namespace plume::scenarios
