#include "vehicles/encounter_memory.h"

#include <algorithm>

namespace plume::vehicles {

void EncounterMemory::next_period(int count) {
  previous_ = sides_;
  previous_count_ = count_;
  count_ = std::clamp(count, 0, kCapacity);
  std::fill_n(sides_.begin(), count_, std::int8_t{0});
}

void EncounterMemory::inherit(int i, int match) {
  if (i < 0 || i >= count_) return;
  sides_[i] = match >= 0 && match < previous_count_ ? previous_[match] : std::int8_t{0};
}

void EncounterMemory::keep(int i, int side) {
  if (i < 0 || i >= count_) return;
  sides_[i] = static_cast<std::int8_t>(side > 0 ? 1 : side < 0 ? -1 : 0);
}

}  // namespace plume::vehicles
