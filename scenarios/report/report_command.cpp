// `plume report DIR`: writes DIR/report.html.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <memory>
#include <string>

#include "components/cli/subcommand_registry.h"
#include "scenarios/folder_lock.h"
#include "scenarios/report/report.h"
#include "scenarios/results_files.h"

namespace plume::scenarios::report {

namespace {

constexpr int kExitUsage = 2;

int report_command(const std::string& dir) {
  try {
    if (!std::filesystem::is_directory(dir)) throw std::runtime_error(dir + ": no such results folder");
    const FolderLock lock(dir, "plume report");  // not while a batch or a merge writes the folder
    write_report(dir);
    std::printf("report: %s\n", (std::filesystem::path(dir) / results_files::kReport).string().c_str());
    return 0;
  } catch (const std::exception& e) {
    // Every failure here is a folder the user named that is not a complete
    // results folder (or cannot be written).
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitUsage;
  }
}

}  // namespace

void register_subcommands() {
  cli::register_subcommand("report", [](CLI::App& app) -> std::function<int()> {
    auto dir = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("report", "Write the HTML report (report.html) of a results folder");
    sub->add_option("dir", *dir, "Results folder (from plume run or plume merge)")->required();
    return [dir] { return report_command(*dir); };
  });
}

}  // namespace plume::scenarios::report
