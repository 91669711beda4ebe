// The world's relay of shared events (world/service/swarm_relay.h): what the
// vehicles publish reaches the next reading in one order whatever the order
// it arrived in, waits for what the states count, and refuses lies.
#include <gtest/gtest.h>

#include "world/service/swarm_relay.h"

namespace plume::world {
namespace {

namespace msg = plume_msgs::msg;

msg::LcdpEvent lcdp(const std::string& id, std::uint32_t index, double x_m = 30.0) {
  msg::LcdpEvent e;
  e.vehicle_id(id);
  e.index(index);
  e.t_s(70.0 + index);
  e.x_m(x_m);
  return e;
}

msg::SourceDeclaration declaration(const std::string& id, const std::string& name) {
  msg::SourceDeclaration d;
  d.vehicle_id(id);
  d.declarator(name);
  return d;
}

std::vector<std::string> ids_of(const std::vector<msg::LcdpEvent>& events) {
  std::vector<std::string> out;
  for (const auto& e : events) out.push_back(e.vehicle_id().to_string() + "#" + std::to_string(e.index()));
  return out;
}

TEST(SwarmRelay, ForwardsByVehicleIdThenIndexWhateverTheArrivalOrder) {
  std::vector<msg::LcdpEvent> a_lcdps, b_lcdps;
  std::vector<msg::SourceDeclaration> a_decl, b_decl;
  SwarmRelay a, b;
  // Arrival orders differ (as over DDS); the forwarded order does not.
  EXPECT_FALSE(a.on_lcdp("auv2", lcdp("auv2", 0)));
  EXPECT_FALSE(a.on_lcdp("auv1", lcdp("auv1", 0)));
  EXPECT_FALSE(a.on_lcdp("auv1", lcdp("auv1", 1)));
  EXPECT_FALSE(b.on_lcdp("auv1", lcdp("auv1", 0)));
  EXPECT_FALSE(b.on_lcdp("auv1", lcdp("auv1", 1)));
  EXPECT_FALSE(b.on_lcdp("auv2", lcdp("auv2", 0)));
  a.forward(a_lcdps, a_decl);
  b.forward(b_lcdps, b_decl);
  const std::vector<std::string> expected{"auv1#0", "auv1#1", "auv2#0"};
  EXPECT_EQ(ids_of(a_lcdps), expected);
  EXPECT_EQ(ids_of(b_lcdps), expected);
  // Forwarded once.
  a.forward(a_lcdps, a_decl);
  EXPECT_TRUE(a_lcdps.empty());
}

TEST(SwarmRelay, IsCompleteOnlyWhenEveryCountedEventHasArrived) {
  SwarmRelay r;
  EXPECT_FALSE(r.on_counts("auv1", 2, 1));
  EXPECT_FALSE(r.complete("auv1"));
  EXPECT_FALSE(r.on_lcdp("auv1", lcdp("auv1", 0)));
  EXPECT_FALSE(r.on_lcdp("auv1", lcdp("auv1", 1)));
  EXPECT_FALSE(r.complete("auv1"));
  EXPECT_EQ(r.missing("auv1"),
            "its VehicleState counted 2 LcdpEvents and 1 SourceDeclarations; 2 and 0 arrived");
  r.on_declaration("auv1", declaration("auv1", "swarm_siz_f"));
  EXPECT_TRUE(r.complete("auv1"));
  EXPECT_TRUE(r.complete("auv9"));  // never heard of: nothing to wait for
  // A vehicle that left is not waited for, and its events go no further.
  EXPECT_FALSE(r.on_counts("auv2", 1, 0));
  r.forget("auv2");
  EXPECT_TRUE(r.complete("auv2"));
  EXPECT_FALSE(r.on_lcdp("auv2", lcdp("auv2", 0)));
  std::vector<msg::LcdpEvent> lcdps;
  std::vector<msg::SourceDeclaration> declarations;
  r.forward(lcdps, declarations);
  EXPECT_EQ(ids_of(lcdps), (std::vector<std::string>{"auv1#0", "auv1#1"}));
  ASSERT_EQ(declarations.size(), 1u);
  EXPECT_EQ(declarations[0].declarator(), "swarm_siz_f");
}

TEST(SwarmRelay, RefusesAGapInTheIndicesAndACountThatShrinks) {
  SwarmRelay r;
  EXPECT_FALSE(r.on_lcdp("auv1", lcdp("auv1", 0)));
  EXPECT_FALSE(r.on_lcdp("auv1", lcdp("auv1", 0)));  // a repeat: ignored
  const auto gap = r.on_lcdp("auv1", lcdp("auv1", 5));
  ASSERT_TRUE(gap);
  EXPECT_EQ(*gap, "LcdpEvent.index = 5: expected 1 (indices count 0, 1, 2, ... without a gap)");
  EXPECT_FALSE(r.on_counts("auv1", 1, 0));
  const auto shrink = r.on_counts("auv1", 0, 0);
  ASSERT_TRUE(shrink);
  EXPECT_EQ(*shrink, "VehicleState.lcdps_published = 0: below the 1 it counted before");
}

TEST(SwarmRelay, AFloodGoesOutAtTheWiresBoundPerReadingTheRestLater) {
  SwarmRelay r;
  for (std::uint32_t i = 0; i < 300; ++i) EXPECT_FALSE(r.on_lcdp("ext1", lcdp("ext1", i)));
  std::vector<msg::LcdpEvent> lcdps;
  std::vector<msg::SourceDeclaration> declarations;
  r.forward(lcdps, declarations);
  ASSERT_EQ(lcdps.size(), SwarmRelay::kMaxPerReading);
  EXPECT_EQ(lcdps.back().index(), 255u);
  r.forward(lcdps, declarations);
  ASSERT_EQ(lcdps.size(), 44u);
  EXPECT_EQ(lcdps.front().index(), 256u);
}

}  // namespace
}  // namespace plume::world
