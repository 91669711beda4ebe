#pragma once
// Fast DDS 2.9's shared-memory transport leaves its files in /dev/shm when
// a process dies without closing them (SIGKILL): segments
// fastrtps_<16 hex> with a lock file fastrtps_<16 hex>_el, and ports
// fastrtps_port<N> with fastrtps_port<N>_el (or _sl) and sem.fastrtps_port<N>_mutex.
// A live owner holds an flock on the lock file; a lock file nobody holds
// belongs to a dead process. This is what `fastdds shm clean`
// (Debian's fastdds-tools) does, done here so a batch needs no Python tool.

#include <cstddef>
#include <filesystem>

namespace plume::scenarios {

struct ShmCleanup {
  std::size_t segments_removed = 0;  // segments and ports of dead processes
  std::size_t in_use = 0;            // left alone: their owners live
};

ShmCleanup clean_stale_shm_segments(const std::filesystem::path& shm_dir = "/dev/shm");

}  // namespace plume::scenarios
