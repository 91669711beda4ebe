#pragma once
// A component is a thin adapter around a pure core: it declares its ports
// (Publisher<T> / Subscriber<T> members) on the bus it is given, reacts to
// samples in its handlers, and may do timed work in step(). It has no main():
// which components share a process, and over which bus, is chosen at deploy
// time (`plume run`, `plume world`, `plume vehicle`, tests).

#include <chrono>
#include <functional>
#include <vector>

#include "components/bus.h"

namespace plume::components {

class Component {
 public:
  using Clock = std::chrono::steady_clock;
  virtual ~Component() = default;

  // Called by the executor between deliveries. `now` is the wall clock, for
  // timeouts and pacing only; simulated time comes from the messages.
  virtual void step(Clock::time_point now) { (void)now; }
  virtual bool finished() const { return false; }
};

// While alive, `bus` steps `components` right after each delivery
// (Bus::set_after_delivery) unless `done()`, so on a bus that delivers on its
// transport thread an answer computed in step() leaves from there. Every
// executor loop holds one around its spinning.
class StepAfterDelivery {
 public:
  StepAfterDelivery(Bus& bus, std::vector<Component*> components, std::function<bool()> done);
  ~StepAfterDelivery();
  StepAfterDelivery(const StepAfterDelivery&) = delete;
  StepAfterDelivery& operator=(const StepAfterDelivery&) = delete;

 private:
  Bus& bus_;
};

struct ExecutorOptions {
  std::chrono::microseconds spin_wait{2000};  // longest wait for a sample per loop
};

// Spins `bus` and steps `components` until every component in `until` is
// finished. Returns false if `deadline` passed first.
bool spin_until_finished(Bus& bus, const std::vector<Component*>& components,
                         const std::vector<const Component*>& until, Component::Clock::time_point deadline,
                         const ExecutorOptions& options = {});

}  // namespace plume::components
