#pragma once
// Ends a process whose DDS teardown hangs. Fast DDS 2.9.1 can deadlock while
// a process deletes its readers and writers (seen twice under load: the
// main thread in delete_datareader waiting for a timer, whose event thread
// waits for a writer's mutex that a receive thread holds while it waits for
// another lock). By then the process's work is written and acknowledged
// (plume world / vehicle linger, plume score wrote its result), so a hung
// teardown must not keep it alive: armed just before the bus and its
// components are destroyed, the watchdog exits with the command's status
// once `limit` has passed, unless the teardown finished first.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace plume::scenarios {

class TeardownWatchdog {
 public:
  TeardownWatchdog(std::chrono::milliseconds limit, std::string who);
  ~TeardownWatchdog();  // the teardown is over: disarms
  TeardownWatchdog(const TeardownWatchdog&) = delete;
  TeardownWatchdog& operator=(const TeardownWatchdog&) = delete;
  // Starts the clock; returns `status`, for `return watchdog.arm(status);`.
  int arm(int status);

 private:
  std::chrono::milliseconds limit_;
  std::string who_;
  std::mutex mutex_;
  std::condition_variable done_cv_;
  bool done_ = false;  // guarded by mutex_
  std::thread thread_;
};

}  // namespace plume::scenarios
