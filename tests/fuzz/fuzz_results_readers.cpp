// libFuzzer harness: the first byte picks a reader of a results folder, the
// rest is what a damaged or hand-edited file holds: a runs.jsonl line, a
// whole runs.jsonl, a summary.json, a trace CSV. Each reader gives a value or
// throws a std::exception with a message; it never crashes.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "scenarios/report/results_folder.h"
#include "scenarios/report/trace_reader.h"
#include "scenarios/results_runs.h"

namespace {

// One scratch file per fuzzing process (the readers take paths).
const std::filesystem::path& scratch() {
  static const std::filesystem::path p =
      std::filesystem::temp_directory_path() / ("plume-fuzz-" + std::to_string(getpid()) + ".txt");
  return p;
}

void write_scratch(const std::string& text) {
  std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  using namespace plume::scenarios;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0:
        (void)score_to_json_line(score_from_json_line(text), LineIdentity{});
        break;
      case 1:
        write_scratch(text);
        (void)read_runs_jsonl(scratch());
        break;
      case 2: {
        report::ResultsFolder folder;
        read_summary_json(nlohmann::ordered_json::parse(text), "summary.json", folder);
        break;
      }
      case 3:
        write_scratch(text);
        (void)report::read_trace_csv(scratch());
        break;
    }
  } catch (const std::exception& e) {
    if (std::string(e.what()).empty()) std::abort();  // an error must say something
  }
  return 0;
}
