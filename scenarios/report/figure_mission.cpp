#include "scenarios/report/figure_mission.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "scenarios/report/markers.h"
#include "scenarios/report/palette.h"
#include "scenarios/report/plot_axes.h"

namespace plume::scenarios::report {

namespace {

// Two panels side by side fit a 1400 px window.
constexpr double kWidthPx = 650.0;
constexpr double kHeightPx = 492.0;
const PlotRect kPlot{52.0, 12.0, 420.0, 420.0};
constexpr double kLegendLeftPx = 484.0;
// Trajectory points closer than this to the last kept one are dropped: the
// trace has one point per 0.01 s, far more than a figure can show.
constexpr double kMinStep_m = 0.15;

// Grey for a concentration: light at the threshold, dark `decades` decades above.
std::string grey(double c, double threshold, double decades) {
  const double t = std::clamp(std::log10(c / threshold) / decades, 0.0, 1.0);
  const int level = static_cast<int>(std::lround(205.0 - 175.0 * t));
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", level, level, level);
  return buf;
}

double decades_of(const PlumeSnapshot& plume, double threshold) {
  double top = threshold * 10.0;
  for (const FilamentDot& f : plume.filaments) top = std::max(top, f.concentration_per_cm3);
  return std::max(1.0, std::ceil(std::log10(top / threshold)));
}

void draw_arrow(SvgWriter& svg, Px tail, Px head, const Paint& paint) {
  const double dx = head.x - tail.x, dy = head.y - tail.y;
  const double len = std::hypot(dx, dy);
  if (len < 0.5) return;
  const double ux = dx / len, uy = dy / len;
  const double head_px = std::min(5.0, 0.45 * len);
  const Px base{head.x - ux * head_px, head.y - uy * head_px};
  svg.line(tail, base, paint);
  svg.polygon({head, {base.x - uy * 0.5 * head_px, base.y + ux * 0.5 * head_px},
               {base.x + uy * 0.5 * head_px, base.y - ux * 0.5 * head_px}},
              Paint().with_fill(paint.stroke).with_class(paint.css_class));
}

void draw_trajectory(SvgWriter& svg, const Axes& axes, const std::vector<TracePoint>& trace, double until_t_s) {
  std::vector<Px> run;
  std::uint8_t mode = 0;
  Eigen::Vector2d last = Eigen::Vector2d::Constant(1e300);
  auto flush = [&] {
    svg.polyline(run, Paint().with_stroke(mode_colour(mode), 1.7).with_class("trajectory"));
  };
  for (std::size_t i = 0; i < trace.size() && trace[i].t_s <= until_t_s; ++i) {
    const TracePoint& p = trace[i];
    const bool last_point = i + 1 == trace.size() || trace[i + 1].t_s > until_t_s;
    if (run.empty()) {
      mode = p.mode;
    } else if (p.mode != mode) {
      // The segment of the new mode starts where the old one ended.
      run.push_back(axes.at(p.p_m.x(), p.p_m.y()));
      flush();
      run = {run.back()};
      mode = p.mode;
      last = p.p_m;
      continue;
    }
    if ((p.p_m - last).norm() >= kMinStep_m || run.empty() || last_point) {
      run.push_back(axes.at(p.p_m.x(), p.p_m.y()));
      last = p.p_m;
    }
  }
  flush();
}

}  // namespace

std::string mission_figure_svg(const Mission& m, const MissionPanel& panel) {
  SvgWriter svg(kWidthPx, kHeightPx, panel.title);
  const world::Area& a = m.area;
  const Axes axes = Axes::equal_aspect(kPlot, AxisSpec{"x (m)", a.x_min_m, a.x_max_m, 10},
                                       AxisSpec{"y (m)", a.y_min_m, a.y_max_m, 10});
  const PlotRect& r = axes.rect();
  const double px_per_m = axes.x().px_per_unit();
  axes.draw_background(svg);
  svg.begin_clip(r.left, r.top, r.width, r.height);

  // Plume: the above-threshold footprint of every filament, weakest first.
  const double threshold = m.detection_threshold_per_cm3;
  double decades = 1.0;
  if (panel.plume) {
    const PlumeSnapshot& plume = *panel.plume;
    decades = decades_of(plume, threshold);
    for (const FilamentDot& f : plume.filaments) {
      const Px c = axes.at(f.p_m.x(), f.p_m.y());
      svg.circle(c.x, c.y, std::max(1.1, f.footprint_m * px_per_m),
                 Paint().with_fill(grey(f.concentration_per_cm3, threshold, decades)).with_class("filament"));
    }
    const Paint arrow = Paint().with_stroke(kFlowArrowColour, 1.0).with_class("flow-arrow");
    for (const FlowArrow& f : plume.flow) {
      const Eigen::Vector2d tip = f.p_m + kFlowArrowScale_s * f.u_mps;
      draw_arrow(svg, axes.at(f.p_m.x(), f.p_m.y()), axes.at(tip.x(), tip.y()), arrow);
    }
  }

  // Success radius around the true source.
  const Px source = axes.at(m.source_m.x(), m.source_m.y());
  svg.circle(source.x, source.y, m.success_radius_m * px_per_m,
             Paint().with_stroke("#555", 1.0).with_dash("5 4").with_class("success-ring"));

  std::set<std::string> declarators;
  // In a swarm each vehicle's LCDPs are ringed in its colour: the LCDPs the
  // swarm shares, and whose they are.
  const bool swarm = m.vehicles.size() > 1;
  for (const MissionVehicle& v : m.vehicles) draw_trajectory(svg, axes, v.trace, panel.until_t_s);
  for (std::size_t k = 0; k < m.vehicles.size(); ++k) {
    const std::string ring = swarm ? vehicle_colour(k) : kLcdpColour;
    for (const LcdpRecord& l : m.vehicles[k].lcdps) {
      if (l.t_s > panel.until_t_s) continue;
      const Px p = axes.at(l.p_m.x(), l.p_m.y());
      svg.circle(p.x, p.y, 3.0, Paint().with_fill("#fff").with_stroke(ring, swarm ? 1.6 : 1.2).with_class("lcdp"));
    }
  }
  // The source under the declarations, which are often within a metre of it.
  draw_marker(svg, MarkerShape::kStar, source, 16.0,
              Paint().with_fill(kSourceColour).with_stroke("#000", 1.0).with_class("source"));
  for (const MissionVehicle& v : m.vehicles) {
    const Px home = axes.at(v.home_m.x(), v.home_m.y());
    draw_marker(svg, MarkerShape::kSquare, home, 10.0, Paint().with_fill(kHomeColour).with_class("home"));
    if (m.vehicles.size() > 1) {
      svg.text({home.x + 8.0, home.y - 6.0}, v.id, TextStyle{11.0, Anchor::kStart, "#000", true, 0.0});
    }
    for (const DeclarationRecord& d : v.declarations) {
      declarators.insert(d.declarator);
      if (d.t_s > panel.until_t_s) continue;
      draw_marker(svg, declarator_marker(d.declarator), axes.at(d.p_m.x(), d.p_m.y()), 13.0,
                  Paint().with_fill(declarator_colour(d.declarator)).with_stroke("#000", 1.0).with_class("declaration"));
    }
  }
  svg.end_clip();
  axes.draw_frame(svg);

  // Legend: what every mark means, then the two scales.
  std::vector<LegendEntry> legend;
  std::set<std::uint8_t> modes;
  for (const MissionVehicle& v : m.vehicles) {
    for (const TracePoint& p : v.trace) {
      if (p.t_s <= panel.until_t_s) modes.insert(p.mode);
    }
  }
  for (const std::uint8_t mode : modes) {
    legend.push_back({LegendEntry::Kind::kLine, mode_label(mode), Paint().with_stroke(mode_colour(mode), 2.5),
                      MarkerShape::kCircle});
  }
  legend.push_back({LegendEntry::Kind::kMarker, "Home", Paint().with_fill(kHomeColour), MarkerShape::kSquare});
  if (swarm) {
    for (std::size_t k = 0; k < m.vehicles.size(); ++k) {
      legend.push_back({LegendEntry::Kind::kMarker, "LCDP of " + m.vehicles[k].id,
                        Paint().with_fill("#fff").with_stroke(vehicle_colour(k), 1.6), MarkerShape::kCircle});
    }
  } else {
    legend.push_back({LegendEntry::Kind::kMarker, "LCDP", Paint().with_fill("#fff").with_stroke(kLcdpColour, 1.2),
                      MarkerShape::kCircle});
  }
  for (const std::string& d : declarators) {
    legend.push_back({LegendEntry::Kind::kMarker, declarator_display_name(d) + " declaration",
                      Paint().with_fill(declarator_colour(d)).with_stroke("#000", 1.0), declarator_marker(d)});
  }
  legend.push_back({LegendEntry::Kind::kMarker, "True source", Paint().with_fill(kSourceColour).with_stroke("#000", 1.0),
                    MarkerShape::kStar});
  legend.push_back({LegendEntry::Kind::kLine, fixed(m.success_radius_m, 0) + " m of the source",
                    Paint().with_stroke("#555", 1.0).with_dash("5 4"), MarkerShape::kCircle});
  legend.push_back({LegendEntry::Kind::kArrow, "Flow (1 m/s = " + fixed(kFlowArrowScale_s, 0) + " m)",
                    Paint().with_stroke(kFlowArrowColour, 1.0), MarkerShape::kCircle});
  double y = r.top + draw_legend(svg, {kLegendLeftPx, r.top}, legend) + 14.0;

  if (panel.plume) {
    svg.text({kLegendLeftPx, y}, "Concentration", TextStyle{12.0, Anchor::kStart, "#222", true, 0.0});
    svg.text({kLegendLeftPx, y + 14.0}, "(molecules/cm³)", TextStyle{11.0, Anchor::kStart, "#444", false, 0.0});
    y += 24.0;
    const int steps = static_cast<int>(decades);
    for (int i = 0; i <= steps; ++i) {
      const double c = threshold * std::pow(10.0, i);
      svg.rect(kLegendLeftPx, y, 18.0, 14.0, Paint().with_fill(grey(c, threshold, decades)).with_stroke("#999", 0.5));
      char label[48];
      std::snprintf(label, sizeof label, i == 0 ? "%.0e (threshold)" : "%.0e", c);
      svg.text({kLegendLeftPx + 24.0, y + 11.0}, label, TextStyle{11.0, Anchor::kStart, "#222", false, 0.0});
      y += 16.0;
    }
  }
  return svg.finish();
}

}  // namespace plume::scenarios::report
