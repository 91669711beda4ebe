#include "scenarios/shard_from_environment.h"

#include <gtest/gtest.h>

#include <map>

#include "scenarios/batch_error.h"

namespace plume::scenarios {
namespace {

Environment env_of(std::map<std::string, std::string> vars) {
  return [vars](const std::string& name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    return it == vars.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}

std::string error_of(const Environment& env, std::optional<std::uint32_t> count = std::nullopt) {
  try {
    shard_from_environment(env, count);
  } catch (const BatchError& e) {
    return e.what();
  }
  return "";
}

TEST(ShardFromEnvironment, SlurmArrayGivesIndexFromTheArrayMinimum) {
  using P = std::pair<std::uint32_t, std::uint32_t>;
  EXPECT_EQ(shard_from_environment(
                env_of({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}),
                std::nullopt),
            P(2, 4));
  // --array=1-4: task 1 is shard 0.
  EXPECT_EQ(shard_from_environment(env_of({{"SLURM_ARRAY_TASK_ID", "1"},
                                           {"SLURM_ARRAY_TASK_MIN", "1"},
                                           {"SLURM_ARRAY_TASK_MAX", "4"},
                                           {"SLURM_ARRAY_TASK_COUNT", "4"},
                                           {"SLURM_ARRAY_TASK_STEP", "1"}}),
                                   std::nullopt),
            P(0, 4));
  EXPECT_NE(error_of(env_of({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"},
                             {"SLURM_ARRAY_TASK_STEP", "2"}})).find("step of 2"),
            std::string::npos);
  EXPECT_NE(error_of(env_of({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}))
                .find("expected a whole number in SLURM_ARRAY_TASK_ID, found \"x\""),
            std::string::npos);
  EXPECT_NE(error_of(env_of({{"SLURM_ARRAY_TASK_ID", "1"}})).find("SLURM_ARRAY_TASK_COUNT is not set"),
            std::string::npos);
  EXPECT_NE(error_of(env_of({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "2"}}), 3).find("disagrees"),
            std::string::npos);
}

TEST(ShardFromEnvironment, KubernetesIndexedJobNeedsTheCount) {
  using P = std::pair<std::uint32_t, std::uint32_t>;
  EXPECT_EQ(shard_from_environment(env_of({{"JOB_COMPLETION_INDEX", "3"}}), 5), P(3, 5));
  EXPECT_NE(error_of(env_of({{"JOB_COMPLETION_INDEX", "3"}})).find("--shard-count N"), std::string::npos);
  EXPECT_NE(error_of(env_of({{"JOB_COMPLETION_INDEX", "5"}}), 5).find("shard 5 of 5 does not exist"), std::string::npos);
}

TEST(ShardFromEnvironment, NeitherEngineIsAClearError) {
  const std::string e = error_of(env_of({}));
  EXPECT_NE(e.find("neither a Slurm job array"), std::string::npos) << e;
  EXPECT_NE(e.find("--shard I/N"), std::string::npos) << e;
}

}  // namespace
}  // namespace plume::scenarios
