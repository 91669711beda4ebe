#include "scenarios/report/results_folder.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "report_test_util.h"
#include "scenarios/report/report.h"

namespace plume::scenarios::report {
namespace {

namespace fs = std::filesystem;

std::string error_of(const fs::path& dir) {
  try {
    load_results_folder(dir);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ResultsFolder, ParsesTraceFileNames) {
  std::uint32_t run = 0;
  std::string vehicle;
  EXPECT_TRUE(parse_trace_name("run_00012_auv_1.csv", run, vehicle));
  EXPECT_EQ(run, 12u);
  EXPECT_EQ(vehicle, "auv_1");
  EXPECT_TRUE(parse_trace_name("run_123456_a.csv", run, vehicle));
  EXPECT_EQ(run, 123456u);
  EXPECT_FALSE(parse_trace_name("run_12.csv", run, vehicle));
  EXPECT_FALSE(parse_trace_name("run__auv1.csv", run, vehicle));
  EXPECT_FALSE(parse_trace_name("run_00001_auv1.txt", run, vehicle));
}

TEST(ResultsFolder, MissingFolderOrFilesAreNamed) {
  const fs::path dir = testing::scratch_dir();
  EXPECT_NE(error_of(dir / "nope").find("nope: no such results folder"), std::string::npos);
  EXPECT_NE(error_of(dir).find("scenario.json: missing"), std::string::npos) << error_of(dir);
  std::ofstream(dir / "scenario.json") << R"({"name": "x", "vehicles": [{"id": "auv1"}]})";
  EXPECT_NE(error_of(dir).find("runs.jsonl: missing"), std::string::npos) << error_of(dir);
  std::ofstream(dir / "runs.jsonl")
      << R"({"run":0,"seed":1,"vehicle":"auv1","declarator":"siz_t","outcome":"over_time","x_m":null,"y_m":null,"t_s":null,"error_m":null,"dx_m":null,"dy_m":null,"t_d_s":null,"t_from_home_s":null,"lcdps":0,"contact_leaf":[0,0,0,0],"lcdp_interval_bins":[0,0,0,0,0,0,0,0,0],"lcdp_interval_sum_s":0.0})"
      << "\n";
  EXPECT_NE(error_of(dir).find("summary.json: missing"), std::string::npos) << error_of(dir);
  std::ofstream(dir / "summary.json") << "{\"scenario\": ";
  EXPECT_NE(error_of(dir).find("summary.json: invalid JSON"), std::string::npos) << error_of(dir);
  std::ofstream(dir / "summary.json") << R"({"scenario": "x"})";
  EXPECT_NE(error_of(dir).find("summary.json: not a summary.json"), std::string::npos) << error_of(dir);
  // write_report passes the same message on.
  EXPECT_THROW(write_report(dir), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(ResultsFolder, InvalidScenarioNamesItsFile) {
  const fs::path dir = testing::scratch_dir();
  std::ofstream(dir / "scenario.json") << R"({"name": "x", "runs": -1})";
  EXPECT_NE(error_of(dir).find("scenario.json"), std::string::npos) << error_of(dir);
}

}  // namespace
}  // namespace plume::scenarios::report
