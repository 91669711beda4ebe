#include "scenarios/shard_from_environment.h"

#include <cstdlib>

#include "scenarios/batch_error.h"

namespace plume::scenarios {

namespace {

std::uint32_t whole_number(const Environment& env, const std::string& name) {
  const std::optional<std::string> text = env(name);
  if (!text) throw BatchError("--shard auto: " + name + " is not set");
  if (text->empty() || text->size() > 9 || text->find_first_not_of("0123456789") != std::string::npos) {
    throw BatchError("--shard auto: expected a whole number in " + name + ", found \"" + *text + "\"");
  }
  return static_cast<std::uint32_t>(std::stoul(*text));
}

}  // namespace

Environment process_environment() {
  return [](const std::string& name) -> std::optional<std::string> {
    const char* v = std::getenv(name.c_str());
    return v ? std::optional<std::string>(v) : std::nullopt;
  };
}

std::pair<std::uint32_t, std::uint32_t> shard_from_environment(const Environment& env,
                                                               std::optional<std::uint32_t> shard_count) {
  std::uint32_t index = 0, count = 0;
  if (env("SLURM_ARRAY_TASK_ID")) {
    const std::uint32_t id = whole_number(env, "SLURM_ARRAY_TASK_ID");
    const std::uint32_t min = env("SLURM_ARRAY_TASK_MIN") ? whole_number(env, "SLURM_ARRAY_TASK_MIN") : 0;
    count = whole_number(env, "SLURM_ARRAY_TASK_COUNT");
    if (env("SLURM_ARRAY_TASK_STEP") && whole_number(env, "SLURM_ARRAY_TASK_STEP") != 1) {
      throw BatchError("--shard auto: the Slurm array has a step of " + *env("SLURM_ARRAY_TASK_STEP") +
                       "; submit it with consecutive indices (e.g. --array=0-" + std::to_string(count - 1) + ")");
    }
    if (id < min) throw BatchError("--shard auto: SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
    index = id - min;
    if (shard_count && *shard_count != count) {
      throw BatchError("--shard-count " + std::to_string(*shard_count) + " disagrees with the Slurm array's " +
                       std::to_string(count) + " tasks");
    }
  } else if (env("JOB_COMPLETION_INDEX")) {
    index = whole_number(env, "JOB_COMPLETION_INDEX");
    if (!shard_count) {
      throw BatchError("--shard auto in a Kubernetes Indexed Job: give the Job's completions with --shard-count N");
    }
    count = *shard_count;
  } else {
    throw BatchError("--shard auto: neither a Slurm job array (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT) nor a "
                     "Kubernetes Indexed Job (JOB_COMPLETION_INDEX) started this process; pass --shard I/N instead");
  }
  if (count == 0 || index >= count) {
    throw BatchError("--shard auto: shard " + std::to_string(index) + " of " + std::to_string(count) +
                     " does not exist (expected 0 <= index < count)");
  }
  return {index, count};
}

}  // namespace plume::scenarios
