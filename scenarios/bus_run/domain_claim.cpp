#include "scenarios/bus_run/domain_claim.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <stdexcept>
#include <string>
#include <thread>

namespace plume::scenarios {

namespace {

// Opens an existing lock file read-only first: in a sticky /tmp another
// user's file cannot be opened with O_CREAT (fs.protected_regular), and
// flock needs no write access.
int open_lock_file(const std::filesystem::path& path) {
  // Not CLOEXEC: the run's processes inherit the claim (see the header).
  int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 && errno == ENOENT) {
    fd = ::open(path.c_str(), O_RDONLY | O_CREAT | O_EXCL, 0666);
    if (fd >= 0) ::fchmod(fd, 0666);  // other users' batches claim through the same file
    if (fd < 0 && errno == EEXIST) fd = ::open(path.c_str(), O_RDONLY);
  }
  return fd;
}

}  // namespace

std::filesystem::path domain_lock_path(const std::filesystem::path& lock_dir, std::uint32_t domain) {
  return lock_dir / ("plume-dds-domain-" + std::to_string(domain) + ".lock");
}

DomainClaim::DomainClaim(std::uint32_t base, std::uint32_t preferred, std::chrono::steady_clock::duration patience,
                         const std::filesystem::path& lock_dir) {
  if (base > kMaxDomainId) {
    throw std::invalid_argument("DDS domain base " + std::to_string(base) + " is above " + std::to_string(kMaxDomainId));
  }
  const std::uint32_t span = std::min(kDomainsPerBatch, kMaxDomainId - base + 1);
  const auto give_up = std::chrono::steady_clock::now() + patience;
  for (;;) {
    for (std::uint32_t k = 0; k < span; ++k) {
      const std::uint32_t domain = base + (preferred + k) % span;
      const int fd = open_lock_file(domain_lock_path(lock_dir, domain));
      if (fd < 0) continue;  // unusable here (another user's file we cannot read): try the next
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        domain_ = domain;
        fd_ = fd;
        return;
      }
      ::close(fd);
    }
    if (std::chrono::steady_clock::now() > give_up) {
      throw std::runtime_error("every DDS domain " + std::to_string(base) + ".." + std::to_string(base + span - 1) +
                               " is claimed by other runs on this host (" + domain_lock_path(lock_dir, base).string() +
                               " ...); wait, or pass another --domain-base");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

DomainClaim::~DomainClaim() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace plume::scenarios
