#pragma once
// `--shard auto`: which shard this process runs, from the array job that
// started it (pure: the environment is passed in).
//   Slurm job array:        SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN,
//                           SLURM_ARRAY_TASK_COUNT (and _STEP, which must be 1):
//                           shard (ID − MIN) / COUNT;
//   Kubernetes Indexed Job: JOB_COMPLETION_INDEX, with the count from
//                           --shard-count (the Job's completions).

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace plume::scenarios {

using Environment = std::function<std::optional<std::string>(const std::string& name)>;

// The process environment (getenv).
Environment process_environment();

// (index, count); throws BatchError naming the variables it looked for when
// neither engine's are set, or when they are malformed.
std::pair<std::uint32_t, std::uint32_t> shard_from_environment(const Environment& env,
                                                               std::optional<std::uint32_t> shard_count);

}  // namespace plume::scenarios
