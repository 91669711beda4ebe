#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "components/inprocess_bus.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/RunInfo.h"
#include "plume_msgs/msg/RunStatus.h"

namespace plume::components {
namespace {

namespace msg = plume_msgs::msg;

// Ad-hoc topics: these tests are about the bus, not the wire contract.
constexpr Topic<msg::LcdpEvent> kT{"t"};
constexpr Topic<msg::LcdpEvent> kA{"a"};
constexpr Topic<msg::LcdpEvent> kB{"b"};
constexpr Topic<msg::RunInfo> kInfo{"info", TopicQos::latched()};
constexpr Topic<msg::RunStatus> kStatus{"status"};
constexpr Topic<msg::RunStatus> kEcho{"echo"};

msg::LcdpEvent event(std::uint32_t index) {
  msg::LcdpEvent e;
  e.vehicle_id("auv1");
  e.index(index);
  e.x_m(index * 1.5);
  return e;
}

TEST(InProcessBus, DeliversEverySampleInPublicationOrderToEveryReader) {
  InProcessBus bus;
  std::vector<std::uint32_t> first, second;
  auto r1 = bus.subscribe(kT, [&](const msg::LcdpEvent& e) { first.push_back(e.index()); });
  auto r2 = bus.subscribe(kT, [&](const msg::LcdpEvent& e) { second.push_back(e.index()); });
  auto w = bus.advertise(kT);
  for (std::uint32_t i = 0; i < 100; ++i) w.publish(event(i));
  ASSERT_EQ(first.size(), 100u);
  for (std::uint32_t i = 0; i < 100; ++i) EXPECT_EQ(first[i], i);
  EXPECT_EQ(first, second);
}

TEST(InProcessBus, DeliversSynchronouslyBeforePublishReturns) {
  InProcessBus bus;
  double seen_x = -1.0;
  auto r = bus.subscribe(kT, [&](const msg::LcdpEvent& e) { seen_x = e.x_m(); });
  auto w = bus.advertise(kT);
  w.publish(event(4));
  EXPECT_DOUBLE_EQ(seen_x, 6.0);
  EXPECT_EQ(bus.spin_once(std::chrono::microseconds(0)), 0u);
}

TEST(InProcessBus, KeepsTopicsApart) {
  InProcessBus bus;
  int a = 0, b = 0;
  auto ra = bus.subscribe(kA, [&](const msg::LcdpEvent&) { ++a; });
  auto rb = bus.subscribe(kB, [&](const msg::LcdpEvent&) { ++b; });
  auto wa = bus.advertise(kA);
  wa.publish(event(0));
  wa.publish(event(1));
  EXPECT_EQ(a, 2);
  EXPECT_EQ(b, 0);
}

TEST(InProcessBus, LateReaderGetsLatchedSampleOnlyFromTransientLocalWriter) {
  InProcessBus bus;
  auto latched = bus.advertise(kInfo);
  auto plain = bus.advertise(kStatus);
  msg::RunInfo info;
  info.run_id("paper/7");
  info.dt_s(0.01);
  latched.publish(info);
  plain.publish(msg::RunStatus{});
  std::vector<std::string> got;
  int statuses = 0;
  auto r = bus.subscribe(kInfo, [&](const msg::RunInfo& i) { got.push_back(i.run_id().to_string()); });
  auto s = bus.subscribe(kStatus, [&](const msg::RunStatus&) { ++statuses; });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], "paper/7");
  EXPECT_EQ(statuses, 0);
}

TEST(InProcessBus, DroppedSubscriberReceivesNothingMore) {
  InProcessBus bus;
  int count = 0;
  auto w = bus.advertise(kT);
  {
    auto r = bus.subscribe(kT, [&](const msg::LcdpEvent&) { ++count; });
    w.publish(event(0));
  }
  w.publish(event(1));
  EXPECT_EQ(count, 1);
}

TEST(InProcessBus, NestedPublishFromHandlerIsDeliveredInOrder) {
  InProcessBus bus;
  auto echo_out = bus.advertise(kEcho);
  std::vector<std::uint32_t> echoed;
  auto echo_in = bus.subscribe(kEcho, [&](const msg::RunStatus& s) { echoed.push_back(s.period()); });
  auto r = bus.subscribe(kT, [&](const msg::LcdpEvent& e) {
    msg::RunStatus s;
    s.period(e.index() * 10);
    echo_out.publish(s);
  });
  auto w = bus.advertise(kT);
  for (std::uint32_t i = 0; i < 5; ++i) w.publish(event(i));
  EXPECT_EQ(echoed, (std::vector<std::uint32_t>{0, 10, 20, 30, 40}));
}

// Declared topics cannot clash (components/topics.h); two ad-hoc ones can.
TEST(InProcessBus, RejectsASecondTypeOnOneTopicName) {
  InProcessBus bus;
  auto w = bus.advertise(kT);
  EXPECT_THROW(bus.advertise(Topic<msg::RunStatus>{kT.name}), std::logic_error);
}

}  // namespace
}  // namespace plume::components
