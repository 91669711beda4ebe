#pragma once
// runs.jsonl: one JSON object per line per (run, vehicle, declarator):
//   {"scenario_digest","master_seed","run","seed","vehicle","declarator",
//    "outcome","x_m","y_m","t_s","error_m","dx_m","dy_m","t_d_s","lcdps"}
// (absent quantities are null). The first four are the line's identity (the
// scenario, the batch's seed, the run and its seed), which a resume checks.
// No wall-clock fields, so equal runs give equal lines. Lines are written in
// run order through a reorder buffer, so the file never depends on how many
// threads produced it; each run's lines go to the file in one write, and a
// failed write is cut back (durable_write.h).

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/durable_write.h"
#include "scenarios/scoring.h"

namespace plume::scenarios {

// Who wrote a line: the scenario (scenario_digest.h) and the batch's master seed.
struct LineIdentity {
  std::string scenario_digest;
  std::uint64_t master_seed = 0;
  bool operator==(const LineIdentity& o) const {
    return scenario_digest == o.scenario_digest && master_seed == o.master_seed;
  }
};

std::string score_to_json_line(const Score& score, const LineIdentity& identity);  // no trailing newline
// Throws std::runtime_error naming what is wrong with the line.
Score score_from_json_line(const std::string& line);

struct RunsFileContent {
  std::vector<Score> scores;        // every complete, well-formed line, in file order
  // Each line's identity; nullopt for lines of plume versions before it.
  std::vector<std::optional<LineIdentity>> identities;
  std::vector<std::uintmax_t> line_end_bytes;  // offset just past each of those lines
  std::uintmax_t valid_bytes = 0;   // length of the prefix those lines occupy
  bool truncated_tail = false;      // the last line was cut short (interrupted write)
};

// Reads runs.jsonl; a missing file is empty. Tolerates a truncated last line
// (no newline and not parseable); any other bad line throws, naming file:line.
RunsFileContent read_runs_jsonl(const std::filesystem::path& path);

// Writes runs in sequence order 0, 1, 2, ... whatever order they finish in.
// Thread-safe. fsyncs at most once a second while runs arrive, and in finish().
class OrderedRunsWriter {
 public:
  // Appends to `path` (creating it); the first submitted sequence number is 0.
  OrderedRunsWriter(const std::filesystem::path& path, LineIdentity identity);
  OrderedRunsWriter(const OrderedRunsWriter&) = delete;
  OrderedRunsWriter& operator=(const OrderedRunsWriter&) = delete;

  // Throws WriteError when the file cannot take a run (it is then cut back
  // to the last whole run and takes no more).
  void submit(std::size_t sequence, std::vector<Score> scores);
  void finish();  // fsync; throws WriteError
  std::size_t written() const;  // runs written so far
  std::size_t buffered() const;  // runs waiting for an earlier one

 private:
  mutable std::mutex mutex_;
  AppendOnlyFile file_;
  LineIdentity identity_;
  std::size_t next_ = 0;
  std::map<std::size_t, std::vector<Score>> pending_;
};

}  // namespace plume::scenarios
