#pragma once
// DDS domains per host: `plume run --bus dds` puts each concurrent run on a
// domain of its own and claims it host-wide with an advisory lock (flock) on
// /tmp/plume-dds-domain-<id>.lock, so two batches on one host (two users, or
// two studies) never share a domain. The lock is released by the kernel
// when the claim ends or every process holding it dies; the run's own
// processes inherit it, so a domain stays claimed while any of them lives
// (with --jobs > 1 so do the processes of runs started meanwhile, which may
// keep a domain claimed a little longer: the next run takes another).
// Components started by hand (`plume world --domain D`) claim nothing.

#include <chrono>
#include <cstdint>
#include <filesystem>

namespace plume::scenarios {

inline constexpr std::uint32_t kMaxDomainId = 232;     // Fast DDS's port formula stays below 65535
inline constexpr std::uint32_t kDomainsPerBatch = 100;  // domains base .. base + 99 (at most 232)

class DomainClaim {
 public:
  // Claims the first free domain in [base, min(base + 99, 232)], trying
  // base + preferred % span first. Waits for one to free up; throws
  // std::runtime_error after `patience`. `lock_dir`: where the lock files
  // live (the default is the host's /tmp).
  DomainClaim(std::uint32_t base, std::uint32_t preferred, std::chrono::steady_clock::duration patience,
              const std::filesystem::path& lock_dir = "/tmp");
  ~DomainClaim();
  DomainClaim(const DomainClaim&) = delete;
  DomainClaim& operator=(const DomainClaim&) = delete;

  std::uint32_t domain() const { return domain_; }

 private:
  std::uint32_t domain_ = 0;
  int fd_ = -1;
};

// The lock file of `domain` under `lock_dir`.
std::filesystem::path domain_lock_path(const std::filesystem::path& lock_dir, std::uint32_t domain);

}  // namespace plume::scenarios
