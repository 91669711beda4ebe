// A process whose DDS teardown hangs (a Fast DDS 2.9.1 deadlock) still ends,
// with its command's status, once the watchdog's limit has passed; a
// teardown that finishes leaves the process alone.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

#include "scenarios/bus_run/teardown_watchdog.h"

namespace plume::scenarios {
namespace {

using namespace std::chrono_literals;

TEST(TeardownWatchdogDeathTest, AHungTeardownEndsTheProcessWithTheCommandsStatus) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        TeardownWatchdog watchdog(200ms, "plume test");
        watchdog.arm(5);
        std::this_thread::sleep_for(30s);  // the hang; the watchdog ends it
        std::exit(0);
      },
      ::testing::ExitedWithCode(5), "plume test: the DDS teardown did not finish within 0.2 s");
}

TEST(TeardownWatchdogDeathTest, ATeardownThatFinishesKeepsItsOwnExit) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        {
          TeardownWatchdog watchdog(200ms, "plume test");
          watchdog.arm(5);
        }  // disarmed
        std::this_thread::sleep_for(400ms);  // past the limit: nothing fires
        std::exit(0);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace plume::scenarios
