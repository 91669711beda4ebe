#pragma once
// Scratch folders and repository paths for the scenario tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "scenarios/batch_runner.h"

// `text` contains `part`; on failure prints the whole text.
#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

namespace plume::scenarios::testing {

inline std::filesystem::path source_dir() { return PLUME_SOURCE_DIR; }

// A fresh, empty folder named after the running test.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "plume_scenarios_tests" /
                                    (std::string(info->test_suite_name()) + "." + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Batch options for tests: results in `dir`, `jobs` threads, no progress output.
inline BatchOptions quiet_batch(const std::filesystem::path& dir, unsigned jobs) {
  BatchOptions o;
  o.out_dir = dir;
  o.jobs = jobs;
  o.progress = Progress::Style::kOff;
  return o;
}

}  // namespace plume::scenarios::testing
