// DDS Security mode (README "Security"): credentials from `plume keys`; a
// secure run gives the same result as a plain one; a participant without
// credentials neither discovers nor injects anything; a vehicle's
// credentials cannot speak for another vehicle nor publish the world's
// topics; a certificate from another CA, or an expired one, is refused with a
// message that names the file and the reason.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "components/dds/dds_bus.h"
#include "components/dds/security_properties.h"
#include "components/topics.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/process_run.h"
#include "scenarios/results_runs.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/scoring.h"
#include "scenarios/security/key_maker.h"
#include "tests/components/child_process.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;
using components::ChildProcess;
using components::dds::check_credentials;
using components::dds::DdsSecurity;

fs::path temp_dir(const std::string& what) {
  const fs::path d = fs::temp_directory_path() / ("plume-security-test-" + std::to_string(getpid())) / what;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Two vehicles, so one vehicle's credentials can try to answer for the other.
std::string write_scenario() {
  const fs::path p = temp_dir("scenario") / "secure2.json";
  const nlohmann::json j = {
      {"name", "secure2"},
      {"vehicles", nlohmann::json::array({{{"id", "auv1"}, {"home_m", {80.0, -30.0}}},
                                          {{"id", "auv2"}, {"home_m", {80.0, 30.0}}}})},
      {"mission", {{"t_max_s", 120.0}, {"spin_up_s", 20.0}}},
      {"runs", 1},
      {"master_seed", 5}};
  std::ofstream(p) << j.dump(2);
  return p.string();
}

std::string error_of(const DdsSecurity& s) {
  try {
    check_credentials(s);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The lines runs.jsonl would hold for this result.
std::string scored_lines(const Scenario& s, const RunResult& r) {
  std::string out;
  for (const auto& score : score_run(scoring_params(s), r)) out += score_to_json_line(score, LineIdentity{}) + "\n";
  return out;
}

struct SecureRunTest : ::testing::Test {
  static void SetUpTestSuite() {
    scenario_path = new std::string(write_scenario());
    keys = new fs::path(temp_dir("keys"));
    const Scenario s = load_scenario_file(*scenario_path);
    security::make_keys(keys->string(), security::scenario_roles(s), {});
  }
  static void TearDownTestSuite() {
    delete scenario_path;
    delete keys;
  }
  static std::string* scenario_path;
  static fs::path* keys;

  ProcessRunOptions options(std::uint32_t offset, bool secure) const {
    ProcessRunOptions o;
    o.plume_exe = PLUME_EXE;
    o.scenario_path = *scenario_path;
    o.domain_base = components::testing::test_domain_id(offset);
    if (secure) o.security_dir = keys->string();
    return o;
  }
  RunResult run_once(const ProcessRunOptions& o) const {
    const Scenario s = load_scenario_file(*scenario_path);
    return run_in_processes(o, s, 0, run_seed_for(s, 0), RunOptions{});
  }
  // A secure run that never starts is retried once on a fresh domain: Fast
  // DDS 2.9 participants that discover each other at the same instant
  // sometimes never finish the authentication handshake (README "Security";
  // the runs stagger their processes, which makes it rare, not impossible —
  // 1 of 3 fresh-clone suites here on a loaded machine). A second stall fails.
  static constexpr int kSecureAttempts = 2;
  static ProcessRunOptions on_fresh_domain(ProcessRunOptions o) {
    o.domain_base = components::testing::test_domain_id(o.domain_base + 100);
    return o;
  }
  RunResult run(const ProcessRunOptions& o) const {
    if (o.security_dir.empty()) return run_once(o);
    try {
      return run_once(o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "secure run on domain %u did not start (%s); retrying once on another domain\n",
                   o.domain_base, e.what());
      return run_once(on_fresh_domain(o));
    }
  }
  std::string lines(const RunResult& r) const { return scored_lines(load_scenario_file(*scenario_path), r); }

  // Runs the secure run with a hostile peer beside it and returns what the
  // peer reports.
  // Each attack gets a domain of its own: the killed attacker of one must not
  // meet the next run.
  std::string run_beside_hostile(std::uint32_t offset, const std::vector<std::string>& hostile_args,
                                 RunResult& result) const {
    ProcessRunOptions o = options(offset, true);
    const fs::path report = temp_dir("hostile-" + std::to_string(offset)) / "report.txt";
    for (int attempt = 1;; ++attempt) {
      // The attacker moves with the run when a stalled start is retried.
      std::vector<std::string> argv{PLUME_HOSTILE_PEER, std::to_string(o.domain_base), "secure2/0"};
      argv.insert(argv.end(), hostile_args.begin(), hostile_args.end());
      ChildProcess hostile(argv, report.string());
      std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the attacker is there first
      try {
        result = run_once(o);
      } catch (const std::exception& e) {
        hostile.terminate();
        hostile.wait();
        if (attempt == kSecureAttempts) throw;
        std::fprintf(stderr, "secure run beside the attacker on domain %u did not start (%s); retrying once\n",
                     o.domain_base, e.what());
        o = on_fresh_domain(o);
        continue;
      }
      hostile.terminate();
      EXPECT_EQ(hostile.wait(), 0);
      return read_file(report);
    }
  }
};
std::string* SecureRunTest::scenario_path = nullptr;
fs::path* SecureRunTest::keys = nullptr;

TEST_F(SecureRunTest, KeysGiveEveryRoleVerifiableCredentials) {
  for (const char* role : {"world", "scorer", "auv1", "auv2"}) {
    EXPECT_EQ(error_of({keys->string(), role}), "(accepted)") << role;
  }
  const std::string world = read_file(*keys / "world" / "permissions.xml");
  EXPECT_NE(world.find("<topic>plume/sensor_reading</topic>"), std::string::npos);
  EXPECT_EQ(world.find("<topic>plume/vehicle_state</topic>"), std::string::npos);
  EXPECT_NE(world.find("<partition>plume/key/*</partition>"), std::string::npos);
  const std::string auv1 = read_file(*keys / "auv1" / "permissions.xml");
  EXPECT_NE(auv1.find("<partition>auv1</partition>"), std::string::npos);
  // SensorReading only in its subscribe rule, held to its own key partition.
  const auto publish = auv1.find("<publish>");
  ASSERT_NE(publish, std::string::npos);
  EXPECT_EQ(auv1.find("<topic>plume/sensor_reading</topic>", publish), std::string::npos);
  EXPECT_LT(auv1.find("<topic>plume/sensor_reading</topic>"), auv1.find("<partition>plume/key/auv1</partition>"));
  EXPECT_EQ(auv1.find("plume/key/auv2"), std::string::npos);
  const std::string scorer = read_file(*keys / "scorer" / "permissions.xml");
  EXPECT_NE(scorer.find("<topic>plume/vehicle_announce</topic>"), std::string::npos);
  EXPECT_EQ(scorer.find("<topic>plume/vehicle_state</topic>"), std::string::npos);
  EXPECT_EQ(fs::status(*keys / "ca.key").permissions() & fs::perms::group_read, fs::perms::none);
  EXPECT_EQ(fs::status(*keys / "auv1" / "key.pem").permissions() & fs::perms::others_read, fs::perms::none);
  EXPECT_EQ(error_of({keys->string(), "auv7"}).find("has no identity 'auv7'") != std::string::npos, true);
}

// Fast DDS's access control holds a vehicle's SensorReading readers to its
// own key partition: auv1's credentials open a reader of auv1's readings and
// none of auv2's, nor one of every vehicle's.
TEST_F(SecureRunTest, VehicleCredentialsCannotReadAnotherVehiclesReadings) {
  components::DdsBusOptions o;
  o.domain_id = components::testing::test_domain_id(90);
  o.security = {keys->string(), "auv1"};
  components::DdsBus bus(o);
  const auto ignore = [](const plume_msgs::msg::SensorReading&) {};
  auto own = bus.subscribe_to_key(components::topics::kSensorReading, "auv1", ignore);
  EXPECT_TRUE(own);
  EXPECT_THROW(bus.subscribe_to_key(components::topics::kSensorReading, "auv2", ignore), std::runtime_error);
  EXPECT_THROW(bus.subscribe(components::topics::kSensorReading, ignore), std::runtime_error);
  // The scorer's credentials read every vehicle's.
  o.security = {keys->string(), "scorer"};
  components::DdsBus scorer_bus(o);
  EXPECT_TRUE(scorer_bus.subscribe(components::topics::kSensorReading, ignore));
}

TEST_F(SecureRunTest, ExpiredOrForeignCertificatesAreRefusedWithTheReason) {
  // Expired: issued by this CA, valid from two days ago until yesterday.
  const fs::path expired = temp_dir("expired");
  fs::copy(*keys, expired, fs::copy_options::recursive);
  security::issue_identity(expired.string(), {"auv1", security::RoleKind::kVehicle}, {-2 * 86400, -86400});
  const std::string e = error_of({expired.string(), "auv1"});
  EXPECT_NE(e.find("auv1/cert.pem refused: certificate has expired on"), std::string::npos) << e;

  // Another CA's certificate in this folder.
  const fs::path other = temp_dir("other-ca");
  security::make_keys(other.string(), {{"auv1", security::RoleKind::kVehicle}}, {});
  const fs::path mixed = temp_dir("mixed");
  fs::copy(*keys, mixed, fs::copy_options::recursive);
  fs::copy_file(other / "auv1" / "cert.pem", mixed / "auv1" / "cert.pem", fs::copy_options::overwrite_existing);
  const std::string f = error_of({mixed.string(), "auv1"});
  EXPECT_NE(f.find("it was not issued by this folder's CA"), std::string::npos) << f;

  // Permissions signed by another CA.
  fs::copy_file(*keys / "auv1" / "cert.pem", mixed / "auv1" / "cert.pem", fs::copy_options::overwrite_existing);
  fs::copy_file(other / "auv1" / "permissions.p7s", mixed / "auv1" / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  const std::string g = error_of({mixed.string(), "auv1"});
  EXPECT_NE(g.find("permissions.p7s does not verify against this folder's CA"), std::string::npos) << g;

  // The command line says it and fails.
  const fs::path out = temp_dir("cli") / "stderr.txt";
  const std::string cmd = std::string(PLUME_EXE) + " vehicle " + *scenario_path + " --id auv1 --domain 3 --security " +
                          expired.string() + " 2> " + out.string();
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_NE(read_file(out).find("certificate has expired"), std::string::npos) << read_file(out);
}

TEST_F(SecureRunTest, SecureRunEqualsThePlainRun) {
  const RunResult plain = run(options(81, false));
  const RunResult secure = run(options(81, true));
  ASSERT_EQ(secure.vehicles.size(), 2u);
  EXPECT_FALSE(secure.vehicles[0].lost);
  EXPECT_FALSE(secure.vehicles[1].lost);
  EXPECT_EQ(lines(secure), lines(plain));
}

TEST_F(SecureRunTest, SignedOnlyRunEqualsThePlainRun) {
  // `plume keys --no-encrypt`: samples authenticated (a GMAC over each DATA
  // submessage), payloads plain. Fast DDS 2.9.1's payload-level SIGN made
  // every receiver fail to decode; this catches a governance that does so.
  const fs::path signed_keys = temp_dir("signed-keys");
  security::GovernanceOptions governance;
  governance.encrypt_payload = false;
  security::make_keys(signed_keys.string(), security::scenario_roles(load_scenario_file(*scenario_path)), governance);
  EXPECT_NE(read_file(signed_keys / "governance.xml").find("<metadata_protection_kind>SIGN"), std::string::npos);
  ProcessRunOptions o = options(87, false);
  o.security_dir = signed_keys.string();
  const RunResult plain = run(options(88, false));
  const RunResult signed_only = run(o);
  ASSERT_EQ(signed_only.vehicles.size(), 2u);
  EXPECT_FALSE(signed_only.vehicles[0].lost);
  EXPECT_FALSE(signed_only.vehicles[1].lost);
  EXPECT_EQ(lines(signed_only), lines(plain));
}

TEST_F(SecureRunTest, ParticipantWithoutCredentialsNeitherDiscoversNorInjects) {
  const RunResult undisturbed = run(options(83, true));
  RunResult attacked;
  const std::string report = run_beside_hostile(84, {"auv1"}, attacked);
  EXPECT_EQ(lines(attacked), lines(undisturbed));
  // Every writer was created (nothing checks a participant without
  // security locally) and none ever matched a reader of the run.
  EXPECT_NE(report.find("plume/vehicle_state created matched 0"), std::string::npos) << report;
  EXPECT_NE(report.find("plume/source_declaration created matched 0"), std::string::npos) << report;
  EXPECT_NE(report.find("plume/run_status created matched 0"), std::string::npos) << report;
  EXPECT_NE(report.find("run_info received 0"), std::string::npos) << report;
}

TEST_F(SecureRunTest, VehicleCredentialsCannotSpeakForAnotherVehicleNorPublishWorldTopics) {
  const RunResult undisturbed = run(options(85, true));
  // auv1's credentials, in auv1's own partition, forging auv2's answers and declarations.
  RunResult attacked;
  const std::string report = run_beside_hostile(86, {"auv2", keys->string(), "auv1", "auv1"}, attacked);
  EXPECT_EQ(lines(attacked), lines(undisturbed));
  EXPECT_NE(report.find("plume/sensor_reading refused"), std::string::npos) << report;
  EXPECT_NE(report.find("plume/run_status refused"), std::string::npos) << report;
  EXPECT_NE(report.find("plume/run_info refused"), std::string::npos) << report;
  // Its vehicle writers exist and match (they are auv1's to use) but what
  // they say about auv2 is ignored.
  EXPECT_NE(report.find("plume/vehicle_state created"), std::string::npos) << report;
  EXPECT_EQ(report.find("plume/vehicle_state created matched 0"), std::string::npos) << report;

  // ...and in auv2's partition it cannot open a vehicle writer at all.
  RunResult attacked2;
  const std::string report2 = run_beside_hostile(87, {"auv2", keys->string(), "auv1", "auv2"}, attacked2);
  EXPECT_EQ(lines(attacked2), lines(undisturbed));
  EXPECT_NE(report2.find("plume/vehicle_state refused"), std::string::npos) << report2;
  EXPECT_NE(report2.find("plume/source_declaration refused"), std::string::npos) << report2;
}

}  // namespace
}  // namespace plume::scenarios
