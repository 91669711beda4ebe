// Page assembly: the sections in reading order — what was run, how it
// compares with the paper's Table I, what missions looked like (Fig. 5), the
// distributions behind the table, and every parameter.

#include <string>
#include <vector>

#include "plume_version.h"
#include "scenarios/report/bar_chart.h"
#include "scenarios/report/figure_declarations.h"
#include "scenarios/report/figure_error_histogram.h"
#include "scenarios/report/figure_outcomes.h"
#include "scenarios/report/figure_time_histogram.h"
#include "scenarios/report/figure_lcdp_statistics.h"
#include "scenarios/report/figure_vehicles.h"
#include "scenarios/report/mission_section.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/parameters_section.h"
#include "scenarios/report/report.h"
#include "scenarios/report/results_folder.h"
#include "scenarios/report/svg_writer.h"
#include "scenarios/report/table_section.h"
#include "scenarios/paper_table1.h"
#include "scenarios/durable_write.h"
#include "scenarios/results_files.h"
#include "scenarios/results_summary.h"

namespace plume::scenarios::report {

namespace {

constexpr const char* kCss = R"(
body { font-family: Helvetica, Arial, sans-serif; color: #222; margin: 0 auto; padding: 16px 24px 40px;
       max-width: 1420px; line-height: 1.4; background: #fafafa; }
h1 { font-size: 26px; margin: 8px 0 4px; }
h2 { font-size: 20px; margin: 32px 0 8px; border-bottom: 2px solid #ddd; padding-bottom: 4px; }
h3 { font-size: 16px; margin: 18px 0 6px; }
.seed { font-weight: normal; color: #666; font-size: 13px; }
.desc { color: #444; margin: 0 0 8px; }
dl.meta { display: grid; grid-template-columns: max-content auto; gap: 2px 14px; margin: 8px 0; font-size: 14px; }
dl.meta dt { color: #666; } dl.meta dd { margin: 0; }
nav { font-size: 14px; margin: 10px 0; } nav a { margin-right: 14px; color: #0b5cad; }
.table-wrap { overflow-x: auto; }
table { border-collapse: collapse; font-size: 13px; background: #fff; }
th, td { border: 1px solid #d0d0d0; padding: 4px 7px; text-align: left; vertical-align: top; }
th { background: #eef1f5; }
tr.paper td { background: #f6f6f6; color: #555; font-style: italic; }
.figrow { display: flex; flex-wrap: wrap; gap: 12px; align-items: flex-start; margin-bottom: 12px; }
figure { margin: 0; background: #fff; border: 1px solid #e0e0e0; padding: 8px; }
figure svg { display: block; }
figcaption { font-size: 13px; color: #333; margin-top: 4px; width: 0; min-width: 100%; }
ul.decl { margin: 4px 0 0; padding-left: 18px; }
.note { font-size: 13px; color: #555; max-width: 1100px; }
.warning { font-size: 14px; color: #8a1c00; background: #fff1ec; border: 1px solid #e8b4a0; padding: 6px 10px; }
.params-grid { display: flex; flex-wrap: wrap; gap: 14px; align-items: flex-start; }
table.params caption { text-align: left; font-weight: bold; padding: 2px 0 4px; }
table.params td:first-child code { font-size: 12px; }
footer { margin-top: 36px; font-size: 12px; color: #777; }
)";

std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + escape_xml(title) + "</h2>\n" + body + "</section>\n";
}

std::string figure(const std::string& svg, const std::string& caption_html) {
  return "<figure>" + svg + "<figcaption>" + caption_html + "</figcaption></figure>\n";
}

std::vector<std::string> declarator_order(const ResultsFolder& f) {
  std::vector<std::string> names;
  for (const auto& [name, m] : f.summary.by_declarator) names.push_back(name);
  return names;
}

const PaperTable1Row* paper_row(const std::string& declarator) {
  for (const PaperTable1Row& p : kPaperTable1) {
    if (p.declarator == declarator) return &p;
  }
  return nullptr;
}

std::string header_html(const ResultsFolder& f) {
  const Scenario& s = f.scenario;
  std::string html = "<header>\n<h1>Plume tracing results: " + escape_xml(s.name) + "</h1>\n";
  if (!s.description.empty()) html += "<p class=\"desc\">" + escape_xml(s.description) + "</p>\n";
  std::size_t runs_in_folder = 0;
  {
    std::vector<std::uint32_t> seen;
    for (const Score& sc : f.scores) {
      if (seen.empty() || seen.back() != sc.run) seen.push_back(sc.run);
    }
    runs_in_folder = seen.size();
  }
  html += "<dl class=\"meta\">";
  auto item = [&](const std::string& k, const std::string& v) {
    html += "<dt>" + escape_xml(k) + "</dt><dd>" + escape_xml(v) + "</dd>";
  };
  item("runs", std::to_string(runs_in_folder) + " in this folder, of " + std::to_string(f.batch.runs) +
                   (f.batch.shard_count > 1 ? " (shard " + std::to_string(f.batch.shard_index) + "/" +
                                                  std::to_string(f.batch.shard_count) + ")"
                                            : std::string()));
  item("master seed", std::to_string(f.batch.master_seed));
  std::string vehicles;
  for (const VehicleSpec& v : s.vehicles) vehicles += (vehicles.empty() ? "" : ", ") + v.id;
  item("vehicles", vehicles);
  item("source", "(" + fixed(s.world.source_m.x(), 1) + ", " + fixed(s.world.source_m.y(), 1) + ") m");
  item("mean flow", "(" + fixed(s.world.flow.mean_mps.x(), 2) + ", " + fixed(s.world.flow.mean_mps.y(), 2) + ") m/s");
  item("T_max", fixed(s.mission.t_max_s, 0) + " s");
  item("written by", "plume " + (f.version.empty() ? std::string("?") : f.version) + ", batch wall time " +
                         fixed(f.batch.wall_time_s, 1) + " s");
  item("folder", f.dir.filename().empty() ? f.dir.parent_path().filename().string() : f.dir.filename().string());
  html += "</dl>\n</header>\n";
  return html;
}

std::string distributions_html(const ResultsFolder& f) {
  const std::vector<std::string> declarators = declarator_order(f);
  std::string html = "<div class=\"figrow\">\n";
  for (const std::string& d : declarators) {
    html += figure(declarations_figure_svg(f.scores, d, f.scenario.world.source_m),
                   "<b>" + escape_xml(declarator_display_name(d)) +
                       "</b>: declared source positions, one marker per run, around the true source (star); "
                       "dashed rings at 2, 5 and 10 m, Table I's error bins.");
  }
  html += "</div>\n<div class=\"figrow\">\n";
  html += figure(bar_chart_svg(error_histogram_spec(f.scores, declarators)),
                 "Declaration error per declarator, 1 m bins; errors up to 10 m are successes (Table I "
                 "columns 5–7 sum these bars: 0–2, 2–5 and 5–10 m), the last bar holds the spurious "
                 "declarations.");
  std::string means;
  for (const auto& [name, m] : f.summary.by_declarator) {
    means += (means.empty() ? "" : "; ") + escape_xml(declarator_display_name(name)) + " ours " +
             (m.mean_time_to_declare_s ? fixed(*m.mean_time_to_declare_s, 2) + " s" : std::string("–"));
    if (const PaperTable1Row* p = paper_row(name)) means += ", paper " + fixed(p->mean_time_to_declare_s, 2) + " s";
  }
  html += figure(bar_chart_svg(time_histogram_spec(f.scores, declarators)),
                 "Time cost T_D of the successful declarations, the paper's (section IV): from the "
                 "first time the vehicle came within 10 m of the source to the declaration. Mean T̄_D: " + means + ".");
  html += "</div>\n<div class=\"figrow\">\n";
  html += figure(bar_chart_svg(contact_leaf_spec(f.summary.by_declarator)),
                 "The LCDPs recorded up to each declaration, by where the Maintain-Plume episode that ended "
                 "in them began: in Find-Plume, or as a re-contact on cloverleaf leaf 1, 2 (cross-flow, "
                 "up-flow of the LCDP) or 3 (down-flow along the centreline; the paper expects it once the "
                 "vehicle has overshot the source).");
  html += figure(bar_chart_svg(lcdp_interval_spec(f.summary.by_declarator)),
                 "Time from each LCDP to the next, up to each declaration; near the source one cloverleaf "
                 "cycle.");
  html += "</div>\n";
  return html;
}

}  // namespace

std::string report_html(const std::filesystem::path& results_dir) {
  const ResultsFolder f = load_results_folder(results_dir);
  const bool several_vehicles = f.summary.by_vehicle.size() > 1;

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     escape_xml("plume-swarm report: " + f.scenario.name) + "</title>\n<style>" + kCss +
                     "</style>\n</head>\n<body>\n";
  html += header_html(f);
  html += "<nav><a href=\"#table-i\">Table I</a><a href=\"#missions\">Missions</a>"
          "<a href=\"#distributions\">Declarations</a><a href=\"#outcomes\">Outcomes</a>";
  if (several_vehicles) html += "<a href=\"#vehicles\">Vehicles</a>";
  html += "<a href=\"#parameters\">Parameters</a></nav>\n";

  html += section("table-i", "Table I against the paper", table_i_html(f));
  html += section("missions", "Missions (cf. the paper's Fig. 5)",
                  "<p class=\"note\">Grey: where the plume is above the detection threshold in the horizontal "
                  "slice at the vehicle's depth (each filament's footprint, darker = more concentrated; "
                  "filaments more than three radii above or below the slice are not drawn); arrows: the flow at the grid nodes; the trajectory "
                  "is coloured by behavior mode.</p>\n" + missions_html(f));
  html += section("distributions", "Declared positions, errors and time cost", distributions_html(f));
  html += section("outcomes", "Outcomes",
                  "<div class=\"figrow\">" +
                      figure(bar_chart_svg(outcomes_spec(f.summary.by_declarator)),
                             "Share of runs per outcome: success (declared within 10 m by T_max), spurious "
                             "declaration (farther), over time (no declaration by T_max); the paper's Table I "
                             "shares as dashed outlines.") +
                      "</div>\n");
  if (several_vehicles) {
    html += section("vehicles", "Vehicles compared",
                    "<div class=\"figrow\">" +
                        figure(bar_chart_svg(vehicles_success_spec(f.summary.by_vehicle)),
                               "Success rate of each vehicle per declarator.") +
                        figure(bar_chart_svg(vehicles_error_spec(f.summary.by_vehicle)),
                               "Mean declaration error of each vehicle's successful declarations.") +
                        "</div>\n");
  }
  html += section("parameters", "Scenario parameters",
                  "<p class=\"note\">As the batch ran them (scenario.json, every default filled in).</p>\n" +
                      parameters_html(f.scenario));
  html += "<footer>Report of the results folder " + escape_xml(f.dir.string()) + ", written by plume " +
          escape_xml(PLUME_VERSION_STRING) + " (plume report). Self-contained: no scripts, nothing fetched.</footer>\n";
  html += "</body>\n</html>\n";
  return html;
}

void write_report(const std::filesystem::path& results_dir) {
  const std::string html = report_html(results_dir);
  write_text_file_atomically(results_dir / results_files::kReport, html);
}

}  // namespace plume::scenarios::report
