#include "components/component.h"

#include <algorithm>

namespace plume::components {

StepAfterDelivery::StepAfterDelivery(Bus& bus, std::vector<Component*> components, std::function<bool()> done)
    : bus_(bus) {
  bus_.set_after_delivery([components = std::move(components), done = std::move(done)] {
    if (done()) return;
    const auto now = Component::Clock::now();
    for (auto* c : components) c->step(now);
  });
}

StepAfterDelivery::~StepAfterDelivery() { bus_.set_after_delivery({}); }

bool spin_until_finished(Bus& bus, const std::vector<Component*>& components,
                         const std::vector<const Component*>& until, Component::Clock::time_point deadline,
                         const ExecutorOptions& options) {
  auto all_done = [&] {
    return std::all_of(until.begin(), until.end(), [](const Component* c) { return c->finished(); });
  };
  // The loop below still steps on timeouts and pacing.
  const StepAfterDelivery after_delivery(bus, components, all_done);
  while (!all_done()) {
    const auto now = Component::Clock::now();
    if (now > deadline) return false;
    for (auto* c : components) c->step(now);
    if (all_done()) break;
    bus.spin_once(options.spin_wait);
  }
  return true;
}

}  // namespace plume::components
