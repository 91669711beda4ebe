#pragma once
// The real `plume` command for tests that act as a user would: run it to
// the end, or start it and keep its pid (to kill it, or to race it).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "components/process/child_process.h"

namespace plume::scenarios::testing {

struct CommandResult {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `env` is prefixed to the command ("NAME=value ").
inline CommandResult plume(const std::string& args, const std::filesystem::path& scratch, const std::string& env = {}) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = env + " " + std::string(PLUME_HOST) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw), slurp_file(out), slurp_file(err)};
}

// Started, not waited for; `exec` makes the pid plume's own.
inline components::ChildProcess start_plume(const std::string& args, const std::filesystem::path& err_path) {
  return components::ChildProcess(
      {"/bin/sh", "-c", "exec " + std::string(PLUME_HOST) + " " + args + " >/dev/null 2>" + err_path.string()});
}

inline std::filesystem::path write_json(const std::filesystem::path& path, const nlohmann::json& j) {
  std::ofstream(path) << j.dump(2);
  return path;
}

inline std::size_t count_lines(const std::string& text) {
  std::size_t n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

}  // namespace plume::scenarios::testing
