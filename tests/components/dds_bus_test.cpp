#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "components/dds/dds_bus.h"
#include "plume_msgs/msg/LcdpEvent.h"
#include "plume_msgs/msg/RunInfo.h"
#include "tests/components/child_process.h"

namespace plume::components {
namespace {

namespace msg = plume_msgs::msg;
using namespace std::chrono_literals;

// Spins both buses until `done()` or the time limit; returns done().
template <class Pred>
bool spin_both(Bus& a, Bus& b, Pred done, std::chrono::milliseconds limit = 10s) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!done() && std::chrono::steady_clock::now() < end) {
    a.spin_once(1ms);
    b.spin_once(1ms);
  }
  return done();
}

TEST(DdsBus, DeliversEverySampleInPublicationOrder) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(1);
  DdsBus writer_bus(options), reader_bus(options);
  std::vector<std::uint32_t> got;
  const Topic<msg::LcdpEvent> order{"plume/test_order"};
  auto r = reader_bus.subscribe(order, [&](const msg::LcdpEvent& e) {
    got.push_back(e.index());
  });
  auto w = writer_bus.advertise(order);
  // Volatile durability: wait for the match by sending a probe until it lands.
  msg::LcdpEvent probe;
  probe.index(1000000);
  ASSERT_TRUE(spin_both(writer_bus, reader_bus, [&] {
    w.publish(probe);
    return !got.empty();
  }));
  got.clear();
  // Bursts of 10 between spins, as a component publishes: well inside the
  // writer's history per instance (components/dds/profiles).
  for (std::uint32_t i = 0; i < 500; ++i) {
    msg::LcdpEvent e;
    e.vehicle_id("auv1");
    e.index(i);
    w.publish(e);
    if (i % 10 == 9) {
      writer_bus.spin_once(std::chrono::microseconds(0));
      reader_bus.spin_once(std::chrono::microseconds(200));
    }
  }
  ASSERT_TRUE(spin_both(writer_bus, reader_bus, [&] {
    return got.size() >= 500 && got.back() != 1000000u;
  }));
  // Probes still in flight may precede the sequence; the sequence itself is whole and ordered.
  std::vector<std::uint32_t> seq;
  for (auto v : got)
    if (v != 1000000u) seq.push_back(v);
  ASSERT_EQ(seq.size(), 500u);
  for (std::uint32_t i = 0; i < 500; ++i) EXPECT_EQ(seq[i], i);
}

// The scorer waits for each vehicle's own writer, not for a count of
// writers that a stranger's may fill; a process leaves once its samples are
// acknowledged.
TEST(DdsBus, KnowsWhoseWritersAReaderMatchedAndWhenItsSamplesAreAcknowledged) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(2);
  DdsBus writer_bus(options), reader_bus(options);
  const Topic<msg::LcdpEvent> topic{"plume/test_matched_writer"};
  SampleOrigin sender;
  std::size_t got = 0;
  auto r = reader_bus.subscribe(topic, [&](const msg::LcdpEvent&, const SampleOrigin& o) {
    sender = o;
    ++got;
  });
  SampleOrigin stranger;
  stranger.prefix.fill(0x5a);
  EXPECT_FALSE(r.matched_writer_of(stranger));
  {
    auto w = writer_bus.advertise(topic);
    ASSERT_TRUE(spin_both(writer_bus, reader_bus, [&] {
      w.publish(msg::LcdpEvent{});
      return got > 0;
    }));
    EXPECT_TRUE(r.matched_writer_of(sender));
    EXPECT_FALSE(r.matched_writer_of(stranger));
    EXPECT_TRUE(spin_both(writer_bus, reader_bus, [&] { return writer_bus.acknowledged(); }));
  }
  // The writer is gone: its participant has no writer matched any more.
  EXPECT_TRUE(spin_both(writer_bus, reader_bus, [&] { return !r.matched_writer_of(sender); }));
}

TEST(DdsBus, LateJoiningReaderGetsTransientLocalSample) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(2);
  DdsBus writer_bus(options);
  const Topic<msg::RunInfo> latched{"plume/test_latched", TopicQos::latched()};
  auto w = writer_bus.advertise(latched);
  msg::RunInfo info;
  info.run_id("paper_table1/42");
  info.run_seed(0xfeedbeefULL);
  w.publish(info);
  std::this_thread::sleep_for(200ms);  // the reader does not exist yet

  DdsBus reader_bus(options);
  std::vector<msg::RunInfo> got;
  auto r = reader_bus.subscribe(latched, [&](const msg::RunInfo& i) { got.push_back(i); });
  ASSERT_TRUE(spin_both(writer_bus, reader_bus, [&] { return !got.empty(); }));
  EXPECT_EQ(got[0].run_id().to_string(), "paper_table1/42");
  EXPECT_EQ(got[0].run_seed(), 0xfeedbeefULL);
}

// Writers advertised for a key (one per key, as the world's per-vehicle
// SensorReading writers): a reader of one key matches that key's writer only
// and gets exactly its samples, in order; two readers of one key on one
// participant both do; a plain reader on the same topic matches every key's
// writer and gets every sample; a key's reader never matches a plain writer.
void expect_keyed_readers_get_their_key_only(bool ros2, std::uint32_t domain) {
  DdsBusOptions options;
  options.domain_id = domain;
  options.ros2_naming = ros2;
  DdsBus writer_bus(options), keyed_bus(options), other_bus(options);
  const Topic<msg::LcdpEvent> events{"plume/test_keyed"};
  struct Got {
    std::vector<std::string> ids;
    std::vector<std::uint32_t> indices;
  };
  auto record = [](Got& g) {
    return [&g](const msg::LcdpEvent& e) {
      g.ids.push_back(e.vehicle_id().to_string());
      g.indices.push_back(e.index());
    };
  };
  Got auv1, auv1_again, auv2, all;
  auto r1 = keyed_bus.subscribe_to_key(events, "auv1", record(auv1));
  auto r1b = other_bus.subscribe_to_key(events, "auv1", record(auv1_again));
  auto r2 = other_bus.subscribe_to_key(events, "auv2", record(auv2));
  auto ra = other_bus.subscribe(events, record(all));
  const char* ids[] = {"auv1", "auv2", "auv3"};
  std::vector<Publisher<msg::LcdpEvent>> w;
  for (const char* id : ids) w.push_back(writer_bus.advertise_to_key(events, id));
  auto plain = writer_bus.advertise(events);
  // auv1's writer: the two auv1 readers and the plain one; auv2's: its reader
  // and the plain one; auv3's and the plain writer: the plain reader only.
  ASSERT_TRUE(spin_both(writer_bus, other_bus, [&] {
    return w[0].matched_readers() == 3 && w[1].matched_readers() == 2 && w[2].matched_readers() == 1 &&
           plain.matched_readers() == 1 && r1.matched_writers() == 1 && r2.matched_writers() == 1 &&
           ra.matched_writers() == 4;
  })) << w[0].matched_readers() << " " << w[1].matched_readers() << " " << w[2].matched_readers() << " "
      << plain.matched_readers();
  spin_both(writer_bus, other_bus, [] { return false; }, 300ms);  // no late match either
  EXPECT_EQ(w[1].matched_readers(), 2u);
  EXPECT_EQ(w[2].matched_readers(), 1u);
  EXPECT_EQ(plain.matched_readers(), 1u);
  constexpr std::uint32_t kSamples = 300;
  for (std::uint32_t i = 0; i < kSamples; ++i) {
    msg::LcdpEvent e;
    e.vehicle_id(ids[i % 3]);
    e.index(i);
    w[i % 3].publish(e);
    if (i % 10 == 9) {
      keyed_bus.spin_once(std::chrono::microseconds(0));
      other_bus.spin_once(std::chrono::microseconds(200));
    }
  }
  ASSERT_TRUE(spin_both(keyed_bus, other_bus, [&] {
    return all.indices.size() >= kSamples && auv1.indices.size() >= kSamples / 3 &&
           auv1_again.indices.size() >= kSamples / 3 && auv2.indices.size() >= kSamples / 3;
  })) << all.indices.size() << " " << auv1.indices.size() << " " << auv2.indices.size();
  spin_both(keyed_bus, other_bus, [] { return false; }, 200ms);  // nothing more may come
  EXPECT_EQ(all.indices.size(), kSamples);
  for (const Got* g : {&auv1, &auv1_again, &auv2}) {
    ASSERT_EQ(g->indices.size(), kSamples / 3);
    const std::uint32_t first = g == &auv2 ? 1 : 0;
    for (std::uint32_t k = 0; k < kSamples / 3; ++k) {
      EXPECT_EQ(g->indices[k], first + 3 * k);
      EXPECT_EQ(g->ids[k], ids[first]);
    }
  }
}

TEST(DdsBus, ReaderOfOneKeyGetsThatKeysSamplesOnly) {
  expect_keyed_readers_get_their_key_only(false, testing::test_domain_id(4));
}

TEST(DdsBus, ReaderOfOneKeyGetsThatKeysSamplesOnlyWithRos2Naming) {
  expect_keyed_readers_get_their_key_only(true, testing::test_domain_id(5));
}

TEST(DdsBus, AKeyWithAPartitionWildcardIsRefused) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(6);
  DdsBus bus(options);
  const Topic<msg::LcdpEvent> events{"plume/test_wildcard"};
  for (const char* key : {"*", "auv?", "auv[12]", "a\\b"}) {
    EXPECT_THROW(bus.advertise_to_key(events, key), std::invalid_argument) << key;
    EXPECT_THROW(bus.subscribe_to_key(events, key, [](const msg::LcdpEvent&) {}), std::invalid_argument) << key;
  }
}

TEST(DdsBus, Ros2NamingPrefixesTopics) {
  DdsBusOptions options;
  options.domain_id = testing::test_domain_id(3);
  options.ros2_naming = true;
  DdsBus bus(options);
  EXPECT_EQ(bus.wire_topic_name("plume/sensor_reading"), "rt/plume/sensor_reading");
}

}  // namespace
}  // namespace plume::components
