#include "world/run_seeds.h"

#include "world/random.h"

namespace plume::world {

std::uint64_t run_seed_for(std::uint64_t master_seed, std::uint32_t run_index) {
  return derive_seed(master_seed, static_cast<std::uint64_t>(run_index));
}

std::uint64_t plume_seed_for(std::uint64_t run_seed) { return derive_seed(run_seed, kPlumeSeedLabel); }

std::uint64_t instrument_seed_for(std::uint64_t run_seed, std::string_view vehicle_id) {
  return derive_seed(run_seed, vehicle_id);
}

}  // namespace plume::world
