// summary.json rows read back (plume merge, expectations, the report) are
// range-checked like runs.jsonl: a hand-edited or damaged count is an error
// naming the field, never a float-to-integer cast out of range.
#include "scenarios/results_summary.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace plume::scenarios {
namespace {

std::string error_reading(nlohmann::json row) {
  try {
    summary_from_json(row);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(SummaryJson, OutOfRangeCountsAreRefusedByName) {
  Summary s;
  s.runs = 10;
  s.success = 9;
  s.success_rate = 0.9;
  s.within_2m = 4;
  const nlohmann::json good = nlohmann::json::parse(summary_to_json(s).dump());
  EXPECT_EQ(error_reading(good), "");
  EXPECT_EQ(summary_from_json(good).success, 9u);

  auto with = [&](const std::string& key, const std::string& value) {
    nlohmann::json j = good;
    j[key] = nlohmann::json::parse(value);
    return j;
  };
  EXPECT_NE(error_reading(with("success", "1e30")).find("success: expected a whole number"), std::string::npos);
  EXPECT_NE(error_reading(with("runs", "5000000000")).find("runs: expected at most 4294967295"), std::string::npos);
  EXPECT_NE(error_reading(with("within_2m", "-1")).find("within_2m: expected a whole number"), std::string::npos);
  nlohmann::json bins = good;
  bins["lcdp_statistics"]["interval_bins"][0]["count"] = 2.5;
  EXPECT_NE(error_reading(bins).find("count: expected a whole number"), std::string::npos);
}

}  // namespace
}  // namespace plume::scenarios
