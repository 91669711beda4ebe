#include "scenarios/bus_run/process_commands.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "components/cli/subcommand_registry.h"
#include "components/dds/dds_bus.h"
#include "scenarios/bus_run/bus_run.h"
#include "scenarios/bus_run/run_recorder.h"
#include "scenarios/bus_run/run_result_json.h"
#include "scenarios/bus_run/teardown_watchdog.h"
#include "scenarios/cli/command_errors.h"
#include "scenarios/cli/duration_option.h"
#include "scenarios/scenario_loader.h"
#include "vehicles/component/vehicle_component.h"
#include "world/service/world_service.h"

namespace plume::scenarios {

namespace {

using Clock = components::Component::Clock;
constexpr int kExitPeerGone = 3;
// The scorer saw a gap in what lock-step must deliver (RunRecorder::gap()).
constexpr int kExitIncompleteRecord = 5;
namespace msg = plume_msgs::msg;

struct CommonArgs {
  std::string scenario;
  std::uint32_t run = 0;
  std::optional<std::uint64_t> seed;  // master seed override, as `plume run --seed`
  std::uint32_t domain = 0;
  std::string transport = "shm";
  bool ros2 = false;
  double startup_timeout_s = 60.0;  // waiting for the other components
  double silence_timeout_s = 10.0;  // nothing heard from the run for this long: peers gone
  std::string security_dir;         // DDS Security credentials (plume keys); empty: none
  std::string peers;                // --peers host[,host...]: unicast discovery peers besides localhost
  std::string discovery_server;     // --discovery-server HOST:PORT
};

void add_common(CLI::App* sub, CommonArgs& a) {
  sub->add_option("scenario", a.scenario, "Scenario file (JSON)")->required();
  sub->add_option("--run", a.run, "Run index within the batch (its seed is derived from the master seed)");
  sub->add_option("--seed", a.seed, "Master seed (overrides the scenario's)");
  sub->add_option("--domain", a.domain, "DDS domain id of this run (0-232)")->check(CLI::Range(0u, 232u));
  sub->add_option("--transport", a.transport, "shm (one host) or udp (several hosts)")
      ->check(CLI::IsMember({"shm", "udp"}));
  sub->add_flag("--ros2", a.ros2, "ROS 2 topic naming (rt/ prefix)");
  sub->add_option("--startup-timeout", a.startup_timeout_s, "Seconds to wait for the other components")
      ->check(duration_option_range());
  sub->add_option("--silence-timeout", a.silence_timeout_s,
                  "Seconds without a message after which the peers are taken to be gone")
      ->check(duration_option_range());
  sub->add_option("--security", a.security_dir,
                  "DDS Security credentials folder (from plume keys); this component uses its own identity in it");
  sub->add_option("--peers", a.peers,
                  "Hosts (names or IPv4 addresses, comma-separated) to announce to by unicast besides localhost; "
                  "implies --transport udp");
  sub->add_option("--discovery-server", a.discovery_server,
                  "HOST:PORT of a Fast DDS Discovery Server (fastdds discovery -i 0) to discover through instead; "
                  "implies --transport udp");
}

// `identity`: the role this process speaks as under --security.
components::DdsBusOptions bus_options(const CommonArgs& a, const std::string& identity) {
  components::DdsBusOptions o;
  o.domain_id = a.domain;
  const bool udp = a.transport == "udp" || !a.peers.empty() || !a.discovery_server.empty();
  o.transport = udp ? components::DdsTransport::kUdp : components::DdsTransport::kSharedMemory;
  o.discovery.peers = components::dds::split_peer_list(a.peers);
  o.discovery.server = a.discovery_server;
  o.ros2_naming = a.ros2;
  if (!a.security_dir.empty()) o.security = {a.security_dir, identity};
  // One wake-up per sample (docs/dds_delivery.md); each loop below hands its
  // component's step to the bus.
  o.delivery = components::dds_delivery_from_environment(components::DdsDelivery::kTransportThread);
  return o;
}

std::chrono::microseconds seconds(double s) {
  return std::chrono::microseconds(static_cast<std::int64_t>(s * 1e6));
}

// Spins until `until` is finished. Fails (returns false, with `why`) when
// nothing at all arrives for the silence timeout once something has, or for
// the startup timeout before.
bool spin_supervised(components::Bus& bus, const std::vector<components::Component*>& components,
                     const components::Component& until, const CommonArgs& a, std::string& why) {
  bool heard = false;
  auto last = Clock::now();
  const components::StepAfterDelivery after_delivery(bus, components, [&until] { return until.finished(); });
  while (!until.finished()) {
    const auto now = Clock::now();
    for (auto* c : components) c->step(now);
    if (until.finished()) break;
    // Samples end the wait at once; the timeout only paces the silence
    // checks, so it is long: each expiry wakes the process (with 2 ms, the
    // 33 processes of a 32-vehicle run woke 16 000 times a second for nothing).
    if (bus.spin_once(std::chrono::microseconds(50000)) > 0) {
      heard = true;
      last = Clock::now();
    } else if (Clock::now() - last > seconds(heard ? a.silence_timeout_s : a.startup_timeout_s)) {
      why = heard ? "nothing heard from the run for " + std::to_string(a.silence_timeout_s) +
                        " s: the world (or every peer) is gone"
                  : "no other component of run " + std::to_string(a.run) + " appeared within " +
                        std::to_string(a.startup_timeout_s) + " s";
      return false;
    }
  }
  return true;
}

// Keeps delivering until every reader has acknowledged this process's last
// samples (the final RunStatus, the last answer, the last events), so a
// reader that lagged — a scorer on a loaded host — still gets them repaired
// from the writers' history; a fixed 0.3 s here lost a lagging scorer the
// run's end (it then heard nothing and gave up). At most kLingerMax: a
// reader that died stays matched until its lease (10 s) runs out.
constexpr auto kLingerMax = std::chrono::seconds(5);
void linger(components::Bus& bus) {
  const auto end = Clock::now() + kLingerMax;
  while (!bus.acknowledged() && Clock::now() < end) bus.spin_once(std::chrono::microseconds(1000));
}

// A process's own teardown (its readers, writers, participant) takes
// milliseconds; past this it hangs (teardown_watchdog.h).
constexpr auto kTeardownMax = std::chrono::seconds(5);

Scenario load(const CommonArgs& a) {
  Scenario s = load_scenario_file(a.scenario);
  if (a.seed) s.master_seed = *a.seed;
  return s;
}

// Who a world that never started waited for, external vehicles marked.
std::string never_came(const Scenario& s, const world::WorldService& world) {
  std::string text;
  for (const auto& id : world.missing_vehicles()) {
    bool external = false;
    for (const auto& v : s.vehicles) external = external || (v.id == id && v.external);
    text += (text.empty() ? "" : ", ") + std::string(external ? "external vehicle " : "vehicle ") + id +
            " never announced itself";
  }
  if (world.missing_observers() > 0) {
    text += (text.empty() ? "" : "; ") + std::to_string(world.missing_observers()) +
            " observer(s) (the scorer) never announced";
  }
  return text.empty() ? "everyone announced, but not every vehicle's SensorReading writer matched its vehicle and the observers" : text;
}

int world_command(const CommonArgs& a, std::size_t observers, double answer_timeout_s, double realtime_speed) {
  const Scenario s = load(a);
  TeardownWatchdog watchdog(kTeardownMax, "plume world");  // first in, last out: outlives the bus
  components::DdsBus bus(bus_options(a, "world"));
  world::WorldServiceConfig wc = world_config(s, a.run, run_seed_for(s, a.run));
  wc.expected_observers = observers;
  wc.publish_clock = a.ros2;
  wc.realtime_speed = realtime_speed;
  wc.lockstep.answer_timeout = std::chrono::milliseconds(static_cast<std::int64_t>(answer_timeout_s * 1000));
  world::WorldService world(bus, wc);
  // The world is the clock: it never times out on silence (a silent vehicle
  // is dropped by the lock-step), only on a run that never starts.
  const auto give_up = Clock::now() + seconds(a.startup_timeout_s);
  const components::StepAfterDelivery after_delivery(bus, {&world}, [&world] { return world.finished(); });
  while (!world.finished()) {
    const auto now = Clock::now();
    world.step(now);
    if (world.phase() == msg::RunStatus_Constants::PHASE_WAITING && now > give_up) {
      std::fprintf(stderr, "plume world: run %s did not start within --startup-timeout %g s on DDS domain %u: %s\n",
                   wc.run_id.c_str(), a.startup_timeout_s, a.domain, never_came(s, world).c_str());
      return watchdog.arm(kExitPeerGone);
    }
    // Answers end the wait at once and the next round runs on the receive
    // thread; the timeout only paces re-sends (50 ms), drops and the start-up
    // checks. With 2 ms it woke the world 500 times a second for nothing —
    // one wake-up in every two or three rounds of a 3-vehicle run at 300x.
    bus.spin_once(std::chrono::microseconds(10000));
  }
  linger(bus);
  for (const auto& id : world.lost_vehicles()) std::fprintf(stderr, "plume world: vehicle %s lost\n", id.c_str());
  const double wall_s = world.mission_wall_s();
  std::printf("plume world: %.2f simulated s in %.3f wall s (%.0fx real time)\n", world.mission_time_s(), wall_s,
              wall_s > 0 ? world.mission_time_s() / wall_s : 0.0);
  return watchdog.arm(0);
}

int vehicle_command(const CommonArgs& a, const std::string& id) {
  const Scenario s = load(a);
  const VehicleSpec* spec = nullptr;
  for (const auto& v : s.vehicles)
    if (v.id == id) spec = &v;
  if (!spec) {
    std::fprintf(stderr, "error: %s: no vehicle with id '%s' in /vehicles\n", a.scenario.c_str(), id.c_str());
    return kExitUsage;
  }
  if (spec->external) {
    std::fprintf(stderr, "error: %s: vehicle '%s' is external (\"external\": true): another program flies it\n",
                 a.scenario.c_str(), id.c_str());
    return kExitUsage;
  }
  TeardownWatchdog watchdog(kTeardownMax, "plume vehicle " + id);
  components::DdsBus bus(bus_options(a, id));
  vehicles::VehicleComponent vehicle(bus, vehicle_config(s, a.run, *spec));
  std::string why;
  if (!spin_supervised(bus, {&vehicle}, vehicle, a, why)) {
    std::fprintf(stderr, "plume vehicle %s: %s\n", id.c_str(), why.c_str());
    return watchdog.arm(kExitPeerGone);
  }
  linger(bus);
  return watchdog.arm(0);
}

int score_command(const CommonArgs& a, const std::string& result_path, bool trace) {
  const Scenario s = load(a);
  // The scorer stays on the WaitSet: what it records depends on the order in
  // which it handles samples of different writers (a vehicle's LcdpEvent
  // beside the world's states and end of run). One WaitSet pass handles every
  // sample that has arrived, in reader order, as the in-process bus does;
  // handled one by one on the receive thread, a swarm3 run over DDS recorded
  // one LCDP more and another closest approach (docs/dds_delivery.md). It is
  // not on the lock-step's path, so this costs no round trip.
  auto scorer_options = bus_options(a, "scorer");
  scorer_options.delivery = components::DdsDelivery::kWaitSet;
  TeardownWatchdog watchdog(kTeardownMax, "plume score");
  components::DdsBus bus(scorer_options);
  RunRecorderConfig rc = recorder_config(s, a.run, run_seed_for(s, a.run));
  rc.record_trace = trace;
  RunRecorder recorder(bus, rc);
  std::string why;
  if (!spin_supervised(bus, {&recorder}, recorder, a, why)) {
    std::fprintf(stderr, "plume score: %s\n", why.c_str());
    return watchdog.arm(kExitPeerGone);
  }
  if (recorder.gap()) return watchdog.arm(kExitIncompleteRecord);
  // The run is over and every answer is in; wait for the scenario's own
  // vehicles to leave, so that events still being repaired after a lag are
  // in too (RunRecorder::still_present). They leave at most kLingerMax after
  // their end; one still here well after that may not have sent all.
  std::vector<std::string> native;
  for (const auto& v : s.vehicles)
    if (!v.external) native.push_back(v.id);
  constexpr auto kLeaveWithin = kLingerMax + std::chrono::seconds(5);
  const auto give_up = Clock::now() + kLeaveWithin;
  auto present = recorder.still_present(native);
  while (!present.empty() && Clock::now() < give_up) {
    bus.spin_once(std::chrono::microseconds(10000));
    present = recorder.still_present(native);
  }
  bus.spin_once(std::chrono::microseconds(0));  // what came with the last departures
  if (!present.empty()) {
    std::string ids;
    for (const auto& id : present) ids += (ids.empty() ? "" : ", ") + id;
    std::fprintf(stderr,
                 "plume score: vehicle(s) %s still present %lld s after the run's end: their last events may "
                 "not have arrived; no result written\n",
                 ids.c_str(), static_cast<long long>(kLeaveWithin.count()));
    return watchdog.arm(kExitIncompleteRecord);
  }
  if (recorder.gap()) return watchdog.arm(kExitIncompleteRecord);
  const nlohmann::json j = recorder.result();
  if (result_path.empty() || result_path == "-") {
    std::printf("%s\n", j.dump().c_str());
  } else {
    std::ofstream out(result_path);
    out << j.dump() << "\n";
    if (!out) {
      std::fprintf(stderr, "error: cannot write %s\n", result_path.c_str());
      return watchdog.arm(1);
    }
  }
  return watchdog.arm(0);
}

}  // namespace

void register_world_subcommand() {
  cli::register_subcommand("world", [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<CommonArgs>();
    auto observers = std::make_shared<std::size_t>(1);
    auto answer_timeout = std::make_shared<double>(2.0);
    auto realtime = std::make_shared<bool>(false);
    auto speed = std::make_shared<double>(1.0);
    CLI::App* sub = app.add_subcommand("world", "Run the plume world service of one run alone, over Fast DDS");
    add_common(sub, *a);
    sub->add_option("--observers", *observers, "Listeners to wait for before starting (the scorer: 1)");
    sub->add_option("--answer-timeout", *answer_timeout, "Seconds before a silent vehicle is dropped")
        ->check(duration_option_range());
    sub->add_flag("--realtime", *realtime,
                  "Pace the world by the wall clock and use each vehicle's latest answer instead of waiting");
    sub->add_option("--speed", *speed, "With --realtime: simulated seconds per wall second")
        ->check(CLI::Range(0.01, 1000.0));
    return [a, observers, answer_timeout, realtime, speed] {
      return run_reporting_errors([&] {
        return world_command(*a, *observers, *answer_timeout, *realtime ? *speed : 0.0);
      });
    };
  });
}

void register_vehicle_subcommand() {
  cli::register_subcommand("vehicle", [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<CommonArgs>();
    auto id = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("vehicle", "Run one vehicle agent of one run alone, over Fast DDS");
    add_common(sub, *a);
    sub->add_option("--id", *id, "The vehicle's id in the scenario's /vehicles")->required();
    return [a, id] { return run_reporting_errors([&] { return vehicle_command(*a, *id); }); };
  });
}

void register_score_subcommand() {
  cli::register_subcommand("score", [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<CommonArgs>();
    auto result = std::make_shared<std::string>();
    auto trace = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand("score", "Record one run over Fast DDS and write its result (JSON)");
    add_common(sub, *a);
    sub->add_option("--result", *result, "Where to write the run's result JSON (default: stdout)");
    sub->add_flag("--trace", *trace, "Include the trajectories");
    return [a, result, trace] { return run_reporting_errors([&] { return score_command(*a, *result, *trace); }); };
  });
}

}  // namespace plume::scenarios
