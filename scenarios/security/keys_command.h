#pragma once
// `plume keys DIR SCENARIO`: the credentials of secure runs of a scenario
// (key_maker.h), for `--security DIR` on plume run / world / vehicle / score.

namespace plume::scenarios::security {

void register_keys_subcommand();

}  // namespace plume::scenarios::security
