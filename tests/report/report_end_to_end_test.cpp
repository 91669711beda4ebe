// A real batch (scenarios/smoke.json, 2 runs, the first traced) reported and
// opened in headless Chromium. The results folder, report.html, the browser's
// DOM and log and a screenshot (report.png) stay in the build tree
// (tests/report/output/smoke_report/) for a person to look at.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "report_test_util.h"
#include "scenarios/batch_runner.h"
#include "scenarios/results_runs.h"
#include "scenarios/report/report.h"
#include "scenarios/scenario_loader.h"

namespace plume::scenarios::report {
namespace {

namespace fs = std::filesystem;
using testing::count;
using testing::slurp;

// A fresh smoke batch with its report in output/<name>/results. Each test
// has its own folder: CTest runs the tests of this program in parallel
// processes.
fs::path smoke_folder(const std::string& name) {
  const fs::path out = fs::path(REPORT_TEST_OUTPUT_DIR) / name;
  fs::remove_all(out);
  Scenario s = load_scenario_file(fs::path(PLUME_SOURCE_DIR) / "scenarios" / "smoke.json");
  s.runs = 2;
  BatchOptions o;
  o.out_dir = out / "results";
  o.jobs = 2;
  o.trace_runs = 1;
  o.progress = Progress::Style::kOff;
  run_batch(s, o);
  write_report(o.out_dir);
  return o.out_dir;
}

// The top-level <svg>...</svg> figures of a page (nested clip <svg>s stay
// inside their figure).
std::vector<std::string> figures_of(const std::string& html) {
  std::vector<std::string> figures;
  std::size_t at = 0;
  while ((at = html.find("<svg", at)) != std::string::npos) {
    int depth = 0;
    std::size_t i = at;
    for (;;) {
      const std::size_t open = html.find("<svg", i);
      const std::size_t close = html.find("</svg>", i);
      if (close == std::string::npos) return figures;
      if (open != std::string::npos && open < close) {
        ++depth;
        i = open + 4;
      } else {
        --depth;
        i = close + 6;
        if (depth == 0) break;
      }
    }
    figures.push_back(html.substr(at, i - at));
    at = i;
  }
  return figures;
}

// Declarations (success or spurious: a position) in runs.jsonl, of run
// `run` (all runs when negative) and declarator `declarator` (all when empty).
std::size_t declared(const fs::path& dir, int run, const std::string& declarator) {
  std::size_t n = 0;
  for (const Score& s : read_runs_jsonl(dir / "runs.jsonl").scores) {
    if (run >= 0 && s.run != static_cast<std::uint32_t>(run)) continue;
    if (!declarator.empty() && s.declarator != declarator) continue;
    n += s.x_m.has_value();
  }
  return n;
}

std::size_t drawing_elements(const std::string& svg) {
  std::size_t n = 0;
  for (const char* e : {"<rect", "<circle", "<line", "<polyline", "<polygon", "<text"}) n += count(svg, e);
  return n;
}

TEST(ReportEndToEnd, PageHoldsEveryFigureAndSectionAndNothingExternal) {
  const fs::path dir = smoke_folder("smoke_page");
  const std::string html = slurp(dir / "report.html");
  ASSERT_FALSE(html.empty());
  for (const char* id : {"table-i", "missions", "distributions", "outcomes", "parameters"}) {
    EXPECT_NE(html.find(std::string("<section id=\"") + id + "\">"), std::string::npos) << id;
  }
  // One vehicle: no per-vehicle comparison.
  EXPECT_EQ(html.find("<section id=\"vehicles\">"), std::string::npos);
  // Two mission panels (first declaration, end) of the traced run 0, two
  // declarator scatters, two histograms, the two LCDP charts (contact leaf,
  // intervals), the outcome chart.
  const std::vector<std::string> figures = figures_of(html);
  ASSERT_EQ(figures.size(), 9u);
  for (const std::string& f : figures) EXPECT_GT(drawing_elements(f), 20u) << f.substr(0, 200);
  EXPECT_EQ(count(html, "<h3>Run "), 1u);
  EXPECT_NE(html.find("Trajectory from the folder's trace CSV"), std::string::npos);
  EXPECT_EQ(html.find("class=\"warning\""), std::string::npos) << "the replay disagrees with the results";
  // The end panel shows run 0's declarations (those in runs.jsonl), LCDPs and the plume.
  ASSERT_GT(declared(dir, 0, ""), 0u);
  EXPECT_EQ(count(figures[1], "class=\"declaration\""), declared(dir, 0, ""));
  EXPECT_GT(count(figures[1], "class=\"lcdp\""), 5u);
  EXPECT_GT(count(figures[0], "class=\"filament\""), 20u);
  // A flow arrow (line and head) at each of the 21 x 21 grid points, but for
  // the odd near-calm point whose arrow would be shorter than half a pixel.
  EXPECT_LE(count(figures[0], "class=\"flow-arrow\""), 2u * 21u * 21u);
  EXPECT_GE(count(figures[0], "class=\"flow-arrow\""), 2u * (21u * 21u - 5u));
  // Scatters: one marker per run that declared.
  EXPECT_EQ(count(figures[2], "class=\"declaration\""), declared(dir, -1, "siz_t"));
  EXPECT_EQ(count(figures[3], "class=\"declaration\""), declared(dir, -1, "siz_f"));
  // Table I: the paper's row and ours per declarator.
  EXPECT_EQ(count(html, "<tr class=\"paper\">"), 2u);
  EXPECT_NE(html.find("ours: SIZ_F (ε_F = 6 m, N_min = 6)"), std::string::npos);
  // Self-contained: no scripts, no links or fetches (the SVG namespace is a name, not a fetch).
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("<img"), std::string::npos);
  EXPECT_EQ(count(html, "http"), count(html, "xmlns=\"http://www.w3.org/2000/svg\""));
}

TEST(ReportEndToEnd, SameFolderGivesTheSamePage) {
  const fs::path dir = smoke_folder("smoke_again");
  EXPECT_EQ(report_html(dir), slurp(dir / "report.html"));
}

TEST(ReportEndToEnd, TwoVehiclesWithoutTracesGetAComparisonAndAReplayedMission) {
  const fs::path dir = fs::path(REPORT_TEST_OUTPUT_DIR) / "two_vehicles" / "results";
  fs::remove_all(dir);
  const Scenario s = scenario_from_json(nlohmann::json::parse(R"({
      "name": "two_vehicles", "runs": 1, "master_seed": 11,
      "vehicles": [{"id": "auv1"}, {"id": "auv2", "home_m": [80, 30]}]})"),
                                        "two_vehicles");
  BatchOptions o;
  o.out_dir = dir;
  o.jobs = 1;
  o.progress = Progress::Style::kOff;
  run_batch(s, o);
  write_report(dir);
  const std::string html = slurp(dir / "report.html");
  EXPECT_NE(html.find("<section id=\"vehicles\">"), std::string::npos);
  EXPECT_NE(html.find("No trace CSV for this run"), std::string::npos);
  EXPECT_EQ(html.find("class=\"warning\""), std::string::npos);
  const std::vector<std::string> figures = figures_of(html);
  // Mission panels (one or two), two scatters, two histograms, two LCDP
  // charts, outcomes, two vehicle charts.
  ASSERT_GE(figures.size(), 10u);
  const std::string& end_panel = figures[figures.size() - 10];
  EXPECT_EQ(count(end_panel, "class=\"home\""), 2u);
  EXPECT_NE(end_panel.find(">auv2</text>"), std::string::npos);
  EXPECT_EQ(count(figures[figures.size() - 2], "class=\"bar\""), 4u);  // 2 vehicles x 2 declarators
}

std::string find_chromium() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    std::size_t start = 0;
    while (start <= dirs.size()) {
      const std::size_t colon = dirs.find(':', start);
      const fs::path candidate = fs::path(dirs.substr(start, colon - start)) / name;
      if (fs::exists(candidate)) return candidate.string();
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  return "";
}

// Headless Chromium with no network, sync or first-run side trips, and a
// fresh profile so nothing from earlier runs is reused.
std::string chromium_command(const std::string& chromium, const fs::path& profile, const std::string& action) {
  return "timeout 180 " + chromium +
         " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --disable-extensions --enable-logging=stderr --v=0"
         " --user-data-dir=" + profile.string() + " " + action;
}

TEST(ReportEndToEnd, OpensInHeadlessChromiumWithoutErrors) {
  const std::string chromium = find_chromium();
  ASSERT_FALSE(chromium.empty()) << "chromium is not installed: the HTML report is checked in a real browser. "
                                    "Run scripts/install_deps.sh (it installs the Debian package chromium).";
  // This folder comes from the real command, whose runs go over the
  // in-process component bus; the report's replay on the bare cores must
  // agree with it.
  const fs::path out = fs::path(REPORT_TEST_OUTPUT_DIR) / "smoke_report";
  fs::remove_all(out);
  fs::create_directories(out);
  const fs::path results = out / "results";
  const std::string run = std::string(PLUME_HOST) + " run " + PLUME_SOURCE_DIR +
                          "/scenarios/smoke.json --runs 2 --trace 1 --jobs 2 --quiet --out " + results.string() +
                          " > " + (out / "plume_run.log").string() + " 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << "plume run failed; see " << out / "plume_run.log";
  write_report(results);
  const fs::path page = fs::absolute(results / "report.html");
  EXPECT_EQ(slurp(page).find("class=\"warning\""), std::string::npos) << "the replay disagrees with plume run";
  const std::string url = "file://" + page.string();

  const fs::path dom = out / "dom.html", dom_log = out / "dom.log";
  int rc = std::system((chromium_command(chromium, out / "profile-dom", "--dump-dom " + url) + " > " +
                        dom.string() + " 2> " + dom_log.string())
                           .c_str());
  ASSERT_EQ(rc, 0) << "chromium --dump-dom failed; see " << dom_log;
  const std::string log = slurp(dom_log);
  // Console messages come out as "...:CONSOLE(line)] message"; a failed
  // fetch as "Failed to load resource". The page must produce neither.
  EXPECT_EQ(log.find("CONSOLE"), std::string::npos) << log;
  EXPECT_EQ(log.find("Failed to load"), std::string::npos) << log;
  const std::string rendered = slurp(dom);
  const std::vector<std::string> figures = figures_of(rendered);
  EXPECT_EQ(figures.size(), figures_of(slurp(page)).size()) << "the browser dropped figures";
  for (const std::string& f : figures) EXPECT_GT(drawing_elements(f), 20u) << f.substr(0, 200);

  const fs::path png = out / "report.png", shot_log = out / "screenshot.log";
  rc = std::system((chromium_command(chromium, out / "profile-shot",
                                     "--hide-scrollbars --window-size=1400,3000 --screenshot=" + png.string() +
                                         " " + url) +
                    " > " + shot_log.string() + " 2>&1")
                       .c_str());
  ASSERT_EQ(rc, 0) << "chromium --screenshot failed; see " << shot_log;
  const std::string image = slurp(png);
  ASSERT_GT(image.size(), 20000u) << png;  // a blank 1400 x 3000 page compresses to far less
  EXPECT_EQ(image.substr(1, 3), "PNG");
  fs::remove_all(out / "profile-dom");
  fs::remove_all(out / "profile-shot");
}

}  // namespace
}  // namespace plume::scenarios::report
