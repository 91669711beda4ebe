// Every handler can learn who sent a sample: each component's view of the
// in-process bus has an origin of its own, stable by name; over Fast DDS the
// origin is the sending participant's GUID prefix.

#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include <chrono>
#include <vector>

#include "components/dds/dds_bus.h"
#include "components/dds/participant_pool.h"
#include "components/inprocess_bus.h"
#include "components/topics.h"
#include "tests/components/child_process.h"

namespace plume::components {
namespace {

namespace msg = plume_msgs::msg;
using namespace std::chrono_literals;

TEST(SampleOrigin, EachInProcessViewHasItsOwnStableOrigin) {
  InProcessBus bus;
  Bus& world = bus.participant("world");
  Bus& auv1 = bus.participant("auv1");
  EXPECT_EQ(&bus.participant("world"), &world);  // same name, same view
  std::vector<SampleOrigin> from;
  auto sub = bus.subscribe(topics::kLcdpEvent,
                           [&](const msg::LcdpEvent&, const SampleOrigin& origin) { from.push_back(origin); });
  auto plain = bus.subscribe(topics::kLcdpEvent, [&](const msg::LcdpEvent&) {});  // the form without origin still works
  auto w_world = world.advertise(topics::kLcdpEvent);
  auto w_auv1 = auv1.advertise(topics::kLcdpEvent);
  auto w_root = bus.advertise(topics::kLcdpEvent);
  w_world.publish(msg::LcdpEvent{});
  w_auv1.publish(msg::LcdpEvent{});
  w_world.publish(msg::LcdpEvent{});
  w_root.publish(msg::LcdpEvent{});
  ASSERT_EQ(from.size(), 4u);
  EXPECT_EQ(from[0], from[2]);
  EXPECT_NE(from[0], from[1]);
  EXPECT_NE(from[0], from[3]);
  EXPECT_NE(from[1], from[3]);
  EXPECT_EQ(from[3], SampleOrigin{});  // the bus itself
  EXPECT_EQ(from[0], static_cast<InProcessBus&>(world).origin());
  // A second bus built the same way numbers its views the same way.
  InProcessBus again;
  EXPECT_EQ(static_cast<InProcessBus&>(again.participant("world")).origin(),
            static_cast<InProcessBus&>(world).origin());
}

TEST(SampleOrigin, LatchedSampleKeepsItsWriterOriginForLateReaders) {
  InProcessBus bus;
  auto w = bus.participant("world").advertise(topics::kRunInfo);
  w.publish(msg::RunInfo{});
  SampleOrigin got{};
  got.prefix[0] = 0xee;
  auto sub = bus.subscribe(topics::kRunInfo, [&](const msg::RunInfo&, const SampleOrigin& o) { got = o; });
  EXPECT_EQ(got, static_cast<InProcessBus&>(bus.participant("world")).origin());
}

TEST(SampleOrigin, OverDdsItIsTheSendingParticipantsGuidPrefix) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(7);
  DdsBus writer_bus(options), reader_bus(options);
  const Topic<msg::LcdpEvent> topic{"plume/test_origin"};
  std::vector<SampleOrigin> from;
  auto r = reader_bus.subscribe(topic, [&](const msg::LcdpEvent&, const SampleOrigin& o) { from.push_back(o); });
  auto w = writer_bus.advertise(topic);
  const auto end = std::chrono::steady_clock::now() + 10s;
  while (from.empty() && std::chrono::steady_clock::now() < end) {
    w.publish(msg::LcdpEvent{});
    writer_bus.spin_once(1ms);
    reader_bus.spin_once(5ms);
  }
  ASSERT_FALSE(from.empty());
  const auto& prefix = dds::participant_for(options.domain_id, options.transport).guid().guidPrefix;
  SampleOrigin expected;
  std::copy(std::begin(prefix.value), std::end(prefix.value), expected.prefix.begin());
  EXPECT_EQ(from.front(), expected);
  EXPECT_EQ(from.front().text().size(), 35u);  // 12 bytes "xx." with no trailing dot
}

}  // namespace
}  // namespace plume::components
