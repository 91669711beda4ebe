#include "scenarios/bus_run/teardown_watchdog.h"

#include <cstdio>
#include <cstdlib>

namespace plume::scenarios {

TeardownWatchdog::TeardownWatchdog(std::chrono::milliseconds limit, std::string who)
    : limit_(limit), who_(std::move(who)) {}

int TeardownWatchdog::arm(int status) {
  if (thread_.joinable()) return status;
  thread_ = std::thread([this, status] {
    std::unique_lock<std::mutex> lock(mutex_);
    if (done_cv_.wait_for(lock, limit_, [this] { return done_; })) return;
    std::fprintf(stderr, "%s: the DDS teardown did not finish within %.1f s (a Fast DDS deadlock); leaving with status %d\n",
                 who_.c_str(), static_cast<double>(limit_.count()) / 1000.0, status);
    std::fflush(nullptr);
    std::_Exit(status);  // destructors would wait on the same locks
  });
  return status;
}

TeardownWatchdog::~TeardownWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
  }
  done_cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

}  // namespace plume::scenarios
