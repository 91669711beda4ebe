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
#include "scenarios/report/page_parts.h"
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
             (m.mean_time_to_declare_s ? fixed(*m.mean_time_to_declare_s, 2) + " s" : std::string("–")) +
             (m.mean_time_to_declare_s_ci95 ? " [" + fixed(m.mean_time_to_declare_s_ci95->lo, 1) + ", " +
                                                  fixed(m.mean_time_to_declare_s_ci95->hi, 1) + "] (95 % interval)"
                                            : std::string());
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

  std::string html = page_head("plume-swarm report: " + f.scenario.name);
  html += header_html(f);
  html += "<nav><a href=\"#table-i\">Table I</a><a href=\"#missions\">Missions</a>"
          "<a href=\"#distributions\">Declarations</a><a href=\"#outcomes\">Outcomes</a>";
  if (several_vehicles) html += "<a href=\"#vehicles\">Vehicles</a>";
  html += "<a href=\"#parameters\">Parameters</a></nav>\n";

  html += section("table-i", "Table I against the paper", table_i_html(f));
  html += section("missions", "Missions (cf. the paper's Fig. 5)",
                  "<p class=\"note\">Grey: where the plume is above the detection threshold (each filament's "
                  "footprint, darker = more concentrated); arrows: the flow at the grid nodes; the trajectory "
                  "is coloured by behavior mode.</p>\n" + missions_html(f));
  html += section("distributions", "Declared positions, errors and time cost", distributions_html(f));
  html += section("outcomes", "Outcomes",
                  "<div class=\"figrow\">" +
                      figure(bar_chart_svg(outcomes_spec(f.summary.by_declarator)),
                             "Share of runs per outcome: success (declared within 10 m by T_max), spurious "
                             "declaration (farther), over time (no declaration by T_max); whiskers: 95 % Wilson "
                             "intervals of ours; the paper's Table I shares as dashed outlines.") +
                      "</div>\n");
  if (several_vehicles) {
    html += section("vehicles", "Vehicles compared",
                    "<div class=\"figrow\">" +
                        figure(bar_chart_svg(vehicles_success_spec(f.summary.by_vehicle)),
                               "Success rate of each vehicle per declarator; whiskers: 95 % Wilson intervals.") +
                        figure(bar_chart_svg(vehicles_error_spec(f.summary.by_vehicle)),
                               "Mean declaration error of each vehicle's successful declarations; whiskers: 95 % "
                               "Student t intervals.") +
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
