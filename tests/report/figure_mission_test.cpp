#include "scenarios/report/figure_mission.h"

#include <gtest/gtest.h>

#include "report_test_util.h"
#include "scenarios/report/palette.h"
#include "vehicles/mode.h"

namespace plume::scenarios::report {
namespace {

using testing::count;

TracePoint at(double t_s, double x, double y, vehicles::Mode mode) {
  TracePoint p;
  p.t_s = t_s;
  p.p_m = {x, y};
  p.mode = static_cast<std::uint8_t>(mode);
  return p;
}

// A vehicle that finds the plume at t = 10 s, traces it, loses it at 20 s,
// declares at 30 s and heads home.
Mission synthetic() {
  Mission m;
  m.source_m = {20.0, 0.0};
  m.detection_threshold_per_cm3 = 100.0;
  MissionVehicle v;
  v.id = "auv1";
  v.home_m = {80.0, -30.0};
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    const vehicles::Mode mode = t < 10 ? vehicles::Mode::kFindPlume
                                : t < 20 ? vehicles::Mode::kMaintainPlume
                                : t < 30 ? vehicles::Mode::kReacquirePlume
                                         : vehicles::Mode::kReturnHome;
    v.trace.push_back(at(t, 80.0 - 1.5 * t, -30.0 + 0.75 * t, mode));
  }
  v.lcdps = {{20.0, {50.0, -15.0}, 0.0}, {25.0, {30.0, -2.0}, 0.0}, {29.0, {24.0, 1.0}, 0.0}};
  v.declarations = {{"siz_t", 30.0, {24.0, 0.5}, 6}, {"siz_f", 35.0, {21.0, 0.2}, 6}};
  m.vehicles.push_back(v);
  m.end_t_s = 40.0;
  m.first_declaration_t_s = 30.0;
  return m;
}

PlumeSnapshot plume_of_three_filaments() {
  PlumeSnapshot s;
  s.filaments = {{{22.0, 0.0}, 0.3, 150.0}, {{30.0, 1.0}, 0.5, 1.0e3}, {{40.0, -2.0}, 0.8, 1.0e5}};
  s.flow = {{{0.0, -50.0}, {2.0, 0.0}}, {{50.0, 0.0}, {1.5, 0.5}}};
  return s;
}

TEST(MissionFigure, DrawsEveryMarkOfTheMission) {
  const Mission m = synthetic();
  const PlumeSnapshot plume = plume_of_three_filaments();
  const std::string svg = mission_figure_svg(m, {"end", &plume, m.end_t_s});
  EXPECT_EQ(count(svg, "class=\"filament\""), 3u);
  EXPECT_EQ(count(svg, "class=\"flow-arrow\""), 4u);  // shaft and head per node
  EXPECT_EQ(count(svg, "class=\"lcdp\""), 3u);
  EXPECT_EQ(count(svg, "class=\"declaration\""), 2u);
  EXPECT_EQ(count(svg, "class=\"home\""), 1u);
  EXPECT_EQ(count(svg, "class=\"source\""), 1u);
  EXPECT_EQ(count(svg, "class=\"success-ring\""), 1u);
  // One trajectory segment per stretch of one mode, in that mode's colour.
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 4u);
  for (std::uint8_t mode = 0; mode < 4; ++mode) {
    EXPECT_NE(svg.find("class=\"trajectory\" fill=\"none\" stroke=\"" + mode_colour(mode)), std::string::npos)
        << int(mode);
    EXPECT_NE(svg.find(">" + mode_label(mode) + "</text>"), std::string::npos) << int(mode);
  }
  for (const char* legend : {">SIZ_T declaration</text>", ">SIZ_F declaration</text>", ">True source</text>",
                             ">LCDP</text>", ">Home</text>", ">x (m)</text>", ">y (m)</text>"}) {
    EXPECT_NE(svg.find(legend), std::string::npos) << legend;
  }
}

// A swarm: every vehicle's trajectory, its LCDPs ringed in its own colour
// with a legend entry each, and the cooperative declaration by its own name.
TEST(MissionFigure, ASwarmShowsWhoseLcdpsAndTheCooperativeDeclaration) {
  Mission m = synthetic();
  MissionVehicle b = m.vehicles.front();
  b.id = "auv2";
  b.home_m = {80.0, 30.0};
  for (TracePoint& p : b.trace) p.p_m.y() = -p.p_m.y();
  b.lcdps = {{22.0, {28.0, 1.5}, 0.0}, {27.0, {23.0, -0.5}, 0.0}};
  b.declarations = {{"swarm_siz_f", 31.0, {20.5, 0.1}, 7}};
  m.vehicles.push_back(b);
  const std::string svg = mission_figure_svg(m, {"end", nullptr, m.end_t_s});
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 2u * count(mission_figure_svg(synthetic(), {"one", nullptr, 40.0}), "class=\"trajectory\""));
  EXPECT_EQ(count(svg, "class=\"lcdp\""), 5u);
  // Rings (and the legend's sample) in the vehicle's colour: 3 + 1 for auv1, 2 + 1 for auv2.
  EXPECT_NE(vehicle_colour(0), vehicle_colour(1));
  EXPECT_EQ(count(svg, "stroke=\"" + vehicle_colour(0) + "\" stroke-width=\"1.60\""), 4u);
  EXPECT_EQ(count(svg, "stroke=\"" + vehicle_colour(1) + "\" stroke-width=\"1.60\""), 3u);
  for (const char* label : {">LCDP of auv1</text>", ">LCDP of auv2</text>", ">Cooperative SIZ_F declaration</text>"}) {
    EXPECT_NE(svg.find(label), std::string::npos) << label;
  }
  EXPECT_EQ(svg.find(">LCDP</text>"), std::string::npos);  // one entry per vehicle instead
  EXPECT_EQ(count(svg, "class=\"declaration\""), 3u);
}

TEST(MissionFigure, ShowsOnlyWhatHappenedByThePanelsTime) {
  const Mission m = synthetic();
  const PlumeSnapshot plume = plume_of_three_filaments();
  const std::string svg = mission_figure_svg(m, {"first", &plume, 32.0});
  EXPECT_EQ(count(svg, "class=\"lcdp\""), 3u);
  EXPECT_EQ(count(svg, "class=\"declaration\""), 1u);  // SIZ_F declares at 35 s
  EXPECT_EQ(count(svg, "class=\"trajectory\""), 4u);  // the return home started at 30 s
  const std::string early = mission_figure_svg(m, {"early", &plume, 15.0});
  EXPECT_EQ(count(early, "class=\"lcdp\""), 0u);
  EXPECT_EQ(count(early, "class=\"trajectory\""), 2u);
  EXPECT_EQ(early.find(">Return home</text>"), std::string::npos);
}

TEST(MissionFigure, ShadesDenserFilamentsDarker) {
  const Mission m = synthetic();
  const PlumeSnapshot plume = plume_of_three_filaments();
  const std::string svg = mission_figure_svg(m, {"shade", &plume, 40.0});
  auto grey_of = [&](std::size_t nth) {
    std::size_t at = 0;
    const std::string key = "class=\"filament\" fill=\"#";
    for (std::size_t i = 0; i <= nth; ++i) at = svg.find(key, at + 1);
    return std::stoi(svg.substr(at + key.size(), 2), nullptr, 16);
  };
  EXPECT_GT(grey_of(0), grey_of(1));
  EXPECT_GT(grey_of(1), grey_of(2));
  EXPECT_NE(svg.find("(threshold)</text>"), std::string::npos);
}

}  // namespace
}  // namespace plume::scenarios::report
