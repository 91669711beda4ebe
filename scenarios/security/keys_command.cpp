#include "scenarios/security/keys_command.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "components/cli/subcommand_registry.h"
#include "scenarios/cli/command_errors.h"
#include "scenarios/scenario_loader.h"
#include "scenarios/security/key_maker.h"

namespace plume::scenarios::security {

namespace {

struct KeysArgs {
  std::string dir;
  std::string scenario;
  std::vector<std::string> vehicles;   // external vehicle ids beyond the scenario's
  std::vector<std::string> observers;  // viewers beyond the scorer
  bool no_encrypt = false;
  int days = 365;
};

int keys_command(const KeysArgs& a) {
  const Scenario s = load_scenario_file(a.scenario);
  const std::vector<Role> roles = scenario_roles(s, a.vehicles, a.observers);
  GovernanceOptions g;
  g.encrypt_payload = !a.no_encrypt;
  Validity v;
  v.not_after_offset_s = static_cast<std::int64_t>(a.days) * 86400;
  make_keys(a.dir, roles, g, v);
  std::printf("plume keys: %s: CA, governance (payload %s), %zu identities:", a.dir.c_str(),
              g.encrypt_payload ? "encrypted" : "signed", roles.size());
  for (const auto& r : roles) std::printf(" %s", r.name.c_str());
  std::printf("\n");
  return 0;
}

}  // namespace

void register_keys_subcommand() {
  cli::register_subcommand("keys", [](CLI::App& app) -> std::function<int()> {
    auto a = std::make_shared<KeysArgs>();
    CLI::App* sub = app.add_subcommand(
        "keys", "Make DDS Security credentials (CA, identities, governance, permissions) for secure runs");
    sub->add_option("dir", a->dir, "Folder to write (an existing CA in it is kept)")->required();
    sub->add_option("scenario", a->scenario, "Scenario file: one identity per vehicle, plus world and scorer")
        ->required();
    sub->add_option("--vehicle", a->vehicles, "Another vehicle id (an external vehicle); repeatable");
    sub->add_option("--observer", a->observers, "Another observer (a viewer); repeatable");
    sub->add_flag("--no-encrypt", a->no_encrypt, "Sign payloads instead of encrypting them");
    sub->add_option("--days", a->days, "Days the certificates and permissions are valid")->check(CLI::Range(1, 36500));
    return [a] { return run_reporting_errors([&] { return keys_command(*a); }); };
  });
}

}  // namespace plume::scenarios::security
