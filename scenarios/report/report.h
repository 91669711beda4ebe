#pragma once
// The HTML report of a results folder: report.html, one self-contained file
// (inline SVG figures and CSS, no scripts, nothing fetched) that opens from
// disk. Built from the folder's files alone (results_folder.h), so any
// folder — sharded, merged, older — can be reported again.

#include <filesystem>
#include <string>

namespace plume::scenarios::report {

// Writes results_dir/report.html. Throws std::runtime_error naming the file
// that is missing or invalid.
void write_report(const std::filesystem::path& results_dir);

// The page write_report() writes (for tests).
std::string report_html(const std::filesystem::path& results_dir);

// Writes sweep_dir/sweep.html (plume sweep's folder: sweep.json and points/).
void write_sweep_report(const std::filesystem::path& sweep_dir);
std::string sweep_report_html(const std::filesystem::path& sweep_dir);

// Adds `plume report DIR` to the plume host (scenarios/app): exit 0 with
// the page's path, 2 with a message on a bad folder.
void register_subcommands();

}  // namespace plume::scenarios::report
