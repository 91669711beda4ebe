// A vehicle of another DDS vendor — Eclipse Cyclone DDS, C API, types from
// its own idlc over idl/ (idl/examples/cyclone_vehicle.c) — declared external
// in a scenario file, flown by `plume run --bus dds` beside a native vehicle
// and scored under the declarator name its assignment gives it. CTest runs
// this inside `unshare -n`: a loopback without multicast, so discovery must
// work by unicast alone.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "components/dds/dds_bus.h"
#include "components/topics.h"
#include "tests/components/child_process.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

// Source at (20, 0), mean flow +x at 2 m/s (the paper's world); the Cyclone
// vehicle starts 30 m down-flow on the centreline, so a few seconds of mission
// give its toy strategy the contacts it declares on.
nlohmann::json cross_vendor_scenario() {
  return nlohmann::json::parse(R"({
    "name": "cross_vendor",
    "description": "A native vehicle and an external Cyclone DDS vehicle, a short mission.",
    "world": { "filaments": { "dispersion": "2d" } },
    "vehicles": [
      { "id": "auv1" },
      { "id": "cv1", "external": true, "declarator_names": ["cyclone_upflow"], "home_m": [50, 0],
        "autopilot": { "speed_command_max_mps": 1.0 } }
    ],
    "mission": { "t_max_s": 30, "spin_up_s": 30 },
    "runs": 1,
    "master_seed": 11
  })");
}

// `ip -o link show` of this network namespace (sysfs may show the host's).
std::string links() {
  std::string out;
  if (FILE* p = popen("ip -o link show", "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  return out;
}

TEST(CrossVendor, HostHasNoMulticastWhereCTestSaysSo) {
  if (!std::getenv("PLUME_EXPECT_NO_MULTICAST")) GTEST_SKIP() << "not run inside unshare -n";
  const std::string l = links();
  EXPECT_NE(l.find("1: lo:"), std::string::npos) << l;
  EXPECT_EQ(testing::count_lines(l), 1u) << "another interface than lo: discovery might use it\n" << l;
  EXPECT_EQ(l.find("MULTICAST"), std::string::npos) << l;
}

TEST(CrossVendor, CycloneVehicleDeclaredExternalIsFlownAndScored) {
  const fs::path dir = fs::temp_directory_path() / "plume_cross_vendor";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = testing::write_json(dir / "cross_vendor.json", cross_vendor_scenario());
  const std::uint32_t domain = components::testing::test_domain_id(81);
  components::ChildProcess cyclone({PLUME_CYCLONE_VEHICLE, std::to_string(domain), "cv1"});
  const auto r = testing::plume("run " + file.string() + " --bus dds --quiet --startup-timeout 30 --domain-base " +
                                    std::to_string(domain) + " --out " + (dir / "out").string(),
                                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(cyclone.wait(), 0);
  std::ifstream runs(dir / "out" / "runs.jsonl");
  int cv_lines = 0, native_lines = 0;
  for (std::string line; std::getline(runs, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.at("vehicle") == "auv1") ++native_lines;
    if (j.at("vehicle") != "cv1") continue;
    ++cv_lines;
    EXPECT_EQ(j.at("declarator"), "cyclone_upflow");
    // It declared (its toy strategy is not judged on accuracy here): not lost, refused or silent.
    EXPECT_TRUE(j.at("outcome") == "success" || j.at("outcome") == "spurious") << line;
    EXPECT_TRUE(j.at("x_m").is_number()) << line;
  }
  EXPECT_EQ(cv_lines, 1);
  EXPECT_EQ(native_lines, 2);  // siz_t, siz_f
}

TEST(CrossVendor, Xcdr2WritersAreReportedByTopicInsteadOfNeverMatching) {
  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(82);
  o.transport = components::DdsTransport::kUdp;
  components::DdsBus bus(o);
  auto in = bus.subscribe(components::topics::kVehicleAnnounce, [](const plume_msgs::msg::VehicleAnnounce&) {});
  components::ChildProcess cyclone({PLUME_CYCLONE_VEHICLE, std::to_string(o.domain_id), "cv9", "--xcdr2"});
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  std::vector<std::string> said;
  while (std::chrono::steady_clock::now() < deadline && said.empty()) {
    bus.spin_once(std::chrono::microseconds(10000));
    said = bus.qos_mismatches();
  }
  ASSERT_FALSE(said.empty()) << "the XCDR2 writer was neither matched nor reported";
  EXPECT_NE(said.front().find("plume/vehicle_announce"), std::string::npos) << said.front();
  EXPECT_NE(said.front().find("data representation"), std::string::npos) << said.front();
  // Fast DDS 2.9 itself counts the writer as matched (it does not check the
  // representation); the peer refuses the match, so nothing would ever arrive.
  cyclone.kill_hard();
}

}  // namespace
}  // namespace plume::scenarios
