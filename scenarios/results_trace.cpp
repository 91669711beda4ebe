#include "scenarios/results_trace.h"

#include <cstdio>
#include <stdexcept>
#include <string>

#include "scenarios/results_files.h"

namespace plume::scenarios {

namespace {

// Names as vehicles::Mode spells them, so a CSV reads without the source.
const char* mode_name(std::uint8_t mode) {
  static constexpr const char* kNames[] = {"find_plume", "maintain_plume", "reacquire_plume",
                                           "return_home", "done"};
  return mode < sizeof kNames / sizeof kNames[0] ? kNames[mode] : "unknown";
}

}  // namespace

std::filesystem::path trace_path(const std::filesystem::path& dir, std::uint32_t run_index,
                                 const std::string& vehicle_id) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%05u_", run_index);
  return dir / results_files::kTraceDir / (std::string(name) + vehicle_id + ".csv");
}

void write_trace_csv(const std::filesystem::path& path, const VehicleRunResult& vehicle) {
  std::filesystem::create_directories(path.parent_path());
  std::FILE* f = std::fopen(path.string().c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + path.string());
  std::fputs("t_s,x_m,y_m,heading_rad,mode,detected,concentration\n", f);
  for (const TracePoint& p : vehicle.trace) {
    std::fprintf(f, "%.2f,%.4f,%.4f,%.5f,%s,%d,%.6g\n", p.t_s, p.p_m.x(), p.p_m.y(), p.heading_rad,
                 mode_name(p.mode), p.detected ? 1 : 0, p.concentration);
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace plume::scenarios
