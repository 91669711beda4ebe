// The two writes a results folder relies on: atomic replacement, and
// appends that are whole or cut back.
#include "scenarios/durable_write.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "test_paths.h"
#include "tests/scenarios/plume_command.h"

namespace plume::scenarios {
namespace {

namespace fs = std::filesystem;

TEST(DurableWrite, AtomicWriteReplacesWholeAndLeavesNoTemporaryFile) {
  const fs::path dir = testing::scratch_dir();
  write_text_file_atomically(dir / "s.json", "old\n");
  write_text_file_atomically(dir / "s.json", "new\n");
  EXPECT_EQ(testing::slurp_file(dir / "s.json"), "new\n");
  EXPECT_FALSE(fs::exists(dir / "s.json.tmp"));
  EXPECT_THROW(write_text_file_atomically(dir / "no" / "such" / "s.json", "x"), WriteError);
}

TEST(DurableWrite, AFailedAppendIsCutBackAndTheFileTakesNoMore) {
  const fs::path dir = testing::scratch_dir();
  const fs::path path = dir / "runs.jsonl";
  ::setenv("PLUME_FAULT_APPEND_LIMIT_BYTES", "10", 1);
  {
    AppendOnlyFile f(path);
    f.append("abcd\n");
    try {
      f.append("efghijkl\n");  // would pass 10 bytes: 5 of it are written, then the "disk" is full
      FAIL() << "the append succeeded";
    } catch (const WriteError& e) {
      EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("cut back to 5 bytes"), std::string::npos) << e.what();
    }
    EXPECT_EQ(testing::slurp_file(path), "abcd\n");
    EXPECT_THROW(f.append("x\n"), WriteError);  // nothing may land after the gap
    EXPECT_EQ(testing::slurp_file(path), "abcd\n");
  }
  ::unsetenv("PLUME_FAULT_APPEND_LIMIT_BYTES");
  AppendOnlyFile again(path);
  EXPECT_EQ(again.size_bytes(), 5u);
  again.append("efghijkl\n");
  again.sync();
  EXPECT_EQ(testing::slurp_file(path), "abcd\nefghijkl\n");
}

}  // namespace
}  // namespace plume::scenarios
