#include "scenarios/bus_run/shm_cleanup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <regex>
#include <string>
#include <system_error>

namespace plume::scenarios {

namespace fs = std::filesystem;

ShmCleanup clean_stale_shm_segments(const fs::path& shm_dir) {
  ShmCleanup out;
  static const std::regex segment_lock("^fastrtps_[0-9a-z]{16}_(el|sl)$");
  static const std::regex port_lock("^fastrtps_port[0-9]{1,5}_(el|sl)$");
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(shm_dir, ec)) {
    const std::string name = e.path().filename().string();
    const bool segment = std::regex_match(name, segment_lock);
    const bool port = !segment && std::regex_match(name, port_lock);
    if (!segment && !port) continue;
    const int fd = ::open(e.path().c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;  // another user's: not ours to judge
    const bool orphan = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
    if (orphan) {
      const std::string data = name.substr(0, name.size() - 3);
      std::error_code ignored;
      fs::remove(shm_dir / data, ignored);
      if (port) fs::remove(shm_dir / ("sem." + data + "_mutex"), ignored);
      fs::remove(e.path(), ignored);
      ++out.segments_removed;
    } else {
      ++out.in_use;
    }
    ::close(fd);
  }
  return out;
}

}  // namespace plume::scenarios
