#include "scenarios/report/mission_section.h"

#include <algorithm>

#include "scenarios/report/figure_mission.h"
#include "scenarios/report/mission_replay.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/svg_writer.h"

namespace plume::scenarios::report {

namespace {

std::string seconds(double t_s) { return fixed(t_s, 1) + " s"; }

// "SIZ_F declared (20.31, 0.28) m at 310.4 s: error 0.42 m, success" for
// every declaration made by `until_t_s`, from runs.jsonl.
std::string declarations_text(const ResultsFolder& folder, std::uint32_t run, double until_t_s, bool several_vehicles) {
  std::string html;
  for (const Score& s : folder.scores) {
    if (s.run != run || !s.t_s || *s.t_s > until_t_s || !s.x_m || !s.y_m) continue;
    html += "<li>" + (several_vehicles ? escape_xml(s.vehicle) + ": " : std::string()) +
            escape_xml(declarator_display_name(s.declarator)) + " declared (" + fixed(*s.x_m, 2) + ", " +
            fixed(*s.y_m, 2) + ") m at " + seconds(*s.t_s) + ": error " +
            (s.error_m ? fixed(*s.error_m, 2) + " m" : std::string("–")) + ", " +
            escape_xml(std::string(to_string(s.outcome))) + "</li>";
  }
  return html.empty() ? std::string() : "<ul class=\"decl\">" + html + "</ul>";
}

std::string figure(const std::string& svg, const std::string& caption) {
  return "<figure class=\"mission\">" + svg + "<figcaption>" + caption + "</figcaption></figure>\n";
}

}  // namespace

std::vector<std::uint32_t> mission_runs(const ResultsFolder& folder) {
  std::vector<std::uint32_t> runs;
  for (const TraceFile& t : folder.traces) {
    const bool scored = std::any_of(folder.scores.begin(), folder.scores.end(),
                                    [&](const Score& s) { return s.run == t.run_index; });
    if (scored && std::find(runs.begin(), runs.end(), t.run_index) == runs.end()) runs.push_back(t.run_index);
    if (runs.size() == kMaxMissionRuns) break;
  }
  if (runs.empty() && !folder.scores.empty()) runs.push_back(folder.scores.front().run);
  return runs;
}

std::string missions_html(const ResultsFolder& folder) {
  // The figures replay the run on the direct loop, which cannot fly another program's vehicle.
  const std::vector<std::string> external = external_vehicle_ids(folder.scenario);
  if (!external.empty()) {
    return "<p class=\"note\">No mission figures: they replay a run, and " + external.front() +
           " is an external vehicle (another program) that no replay can fly.</p>\n";
  }
  std::string html;
  for (const std::uint32_t run : mission_runs(folder)) {
    const Mission m = replay_mission(folder, run);
    const bool several = m.vehicles.size() > 1;
    std::vector<double> times;
    if (m.first_declaration_t_s) times.push_back(*m.first_declaration_t_s);
    times.push_back(m.end_t_s);
    const std::vector<PlumeSnapshot> plumes = plume_snapshots(folder.scenario, m.run_seed, times);

    html += "<h3>Run " + std::to_string(run) + " <span class=\"seed\">(seed " + std::to_string(m.run_seed) +
            ")</span></h3>\n<div class=\"figrow\">\n";
    const std::string run_name = "Run " + std::to_string(run);
    if (m.first_declaration_t_s) {
      const double t = *m.first_declaration_t_s;
      html += figure(mission_figure_svg(m, {run_name + " at the first declaration", &plumes.front(), t}),
                     "<b>(a)</b> " + run_name + " at t = " + seconds(t) +
                         ", the first declaration: the plume and flow at that moment, the trajectory and "
                         "LCDPs so far." +
                         declarations_text(folder, run, t, several));
    }
    html += figure(mission_figure_svg(m, {run_name + " at the end of the mission", &plumes.back(), m.end_t_s}),
                   std::string("<b>(") + (m.first_declaration_t_s ? "b" : "a") + ")</b> " + run_name +
                       " at the end, t = " + seconds(m.end_t_s) +
                       ": the whole mission, every declaration and LCDP; the plume and flow at the end." +
                       declarations_text(folder, run, m.end_t_s, several));
    html += "</div>\n<p class=\"note\">" +
            std::string(m.trajectory_from_trace ? "Trajectory from the folder's trace CSV; "
                                                : "No trace CSV for this run (plume run --trace K writes them): "
                                                  "trajectory from a replay of the run; ") +
            "LCDPs, plume and flow re-simulated from the scenario and the run seed. Times are mission "
            "time, from leaving home.</p>\n";
    for (const std::string& w : m.warnings) html += "<p class=\"warning\">Warning: " + escape_xml(w) + "</p>\n";
  }
  return html;
}

}  // namespace plume::scenarios::report
