// A batch run over DDS whose every component discovers through a Fast DDS
// Discovery Server (`fastdds discovery`, Debian's fastdds-tools) instead of
// announcements, inside a namespace without multicast (CTest runs this
// binary under `unshare -n`): the results equal the in-process batch.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "tests/components/child_process.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;

std::string sorted_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

TEST(DiscoveryServer, BatchThroughAFastDdsDiscoveryServerEqualsTheInProcessBatch) {
  const fs::path dir = fs::temp_directory_path() / "plume_discovery_server";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = testing::write_json(dir / "ds.json", nlohmann::json::parse(R"({
    "name": "ds", "vehicles": [{ "id": "auv1" }, { "id": "auv2", "home_m": [80, 30] }],
    "mission": { "t_max_s": 40, "spin_up_s": 20 }, "runs": 2, "master_seed": 5 })"));
  const std::string port = std::to_string(20000 + getpid() % 20000);
  components::ChildProcess server({PLUME_DISCOVERY_SERVER, "-i", "0", "-l", "127.0.0.1", "-p", port});
  const auto dds = testing::plume("run " + file.string() + " --bus dds --quiet --jobs 1 --discovery-server 127.0.0.1:" +
                                      port + " --domain-base " + std::to_string(10 + getpid() % 120) + " --out " +
                                      (dir / "dds").string(),
                                  dir);
  ASSERT_EQ(dds.status, 0) << dds.err;
  const auto local = testing::plume("run " + file.string() + " --quiet --out " + (dir / "local").string(), dir);
  ASSERT_EQ(local.status, 0) << local.err;
  const std::string a = sorted_lines(testing::slurp_file(dir / "dds" / "runs.jsonl"));
  EXPECT_EQ(testing::count_lines(a), 8u);  // 2 runs x 2 vehicles x 2 declarators
  EXPECT_EQ(a, sorted_lines(testing::slurp_file(dir / "local" / "runs.jsonl")));
  server.kill_hard();
}

TEST(DiscoveryServer, AnUnusableServerAddressIsRefusedByName) {
  const fs::path dir = fs::temp_directory_path() / "plume_discovery_server_bad";
  fs::create_directories(dir);
  const auto r = testing::plume(std::string("world ") + PLUME_SOURCE_DIR + "/scenarios/smoke.json --discovery-server nowhere",
                                dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("discovery server 'nowhere': expected HOST:PORT"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace plume::scenarios
