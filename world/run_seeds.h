#pragma once
// The seeds of one run, shared by every driver of the world (the direct loop,
// the world service, the report's replay) so they all draw the same numbers.
// Each is a derive_seed() child (random.h), so nothing depends on the order
// in which vehicles are served or on how many there are.

#include <cstdint>
#include <string_view>

namespace plume::world {

// "world/plume" cannot be a vehicle id (ids have no '/'), so the plume's
// stream never coincides with an instrument's.
inline constexpr std::string_view kPlumeSeedLabel = "world/plume";

// Run i of a batch: derive_seed(master_seed, i).
std::uint64_t run_seed_for(std::uint64_t master_seed, std::uint32_t run_index);
// The plume model's: derive_seed(run_seed, kPlumeSeedLabel).
std::uint64_t plume_seed_for(std::uint64_t run_seed);
// One vehicle's instrument: derive_seed(run_seed, vehicle_id).
std::uint64_t instrument_seed_for(std::uint64_t run_seed, std::string_view vehicle_id);

}  // namespace plume::world
