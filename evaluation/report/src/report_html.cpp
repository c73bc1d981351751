// The HTML page of `fpx report`: the seed thesis' chapter 6 tables and
// figures per environment, inline SVG and CSS only.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fpx/evaluation/report/svg_charts.hpp"
#include "fpx/geometry/svg.hpp"
#include "fpx/geometry/trajectory_io.hpp"
#include "report_parts.hpp"

namespace fpx::evaluation::report_detail {

using geometry::xml_escape;

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px auto; max-width: 1360px; color: #222; padding: 0 16px; }
h1 { font-size: 26px; } h2 { border-bottom: 2px solid #ccc; padding-bottom: 4px; margin-top: 40px; }
h3 { margin-top: 28px; }
table { border-collapse: collapse; margin: 8px 0 16px; }
th, td { border: 1px solid #bbb; padding: 4px 10px; text-align: right; }
th { background: #eee; } td:first-child, th:first-child { text-align: left; }
caption { text-align: left; padding: 4px 0; color: #444; }
#tab-floorplan-loc td:nth-child(2), #tab-floorplan-loc th:nth-child(2),
#tab-runs-missing td:not(:nth-child(3)), #tab-runs-missing th:not(:nth-child(3)) { text-align: left; }
figure { margin: 12px 0 24px; }
figcaption { font-size: 14px; color: #444; max-width: 1100px; margin-top: 6px; }
.panels { display: flex; flex-wrap: wrap; gap: 10px; align-items: flex-start; }
.panels svg { border: 1px solid #ddd; }
.note { color: #8a4a00; }
.missing { color: #b00020; }
code { background: #f3f3f3; padding: 0 3px; }
)";

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "&#8211;";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string pm(const MeanInterval& m, int decimals) {
  if (m.n < 2) return fixed(m.mean, decimals) + " (1 run)";
  return fixed(m.mean, decimals) + " &#177; " + fixed(m.std, decimals + 1);
}

std::string html_id(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_';
  return out;
}

std::string bin_label(const std::vector<double>& edges, std::size_t k) {
  char buf[48];
  if (k + 1 < edges.size())
    std::snprintf(buf, sizeof buf, "%g\u2013%g", edges[k], edges[k + 1]);
  else
    std::snprintf(buf, sizeof buf, "\u2265%g", edges[k]);
  return buf;
}

const RunResult* map_run(const SweepResults& sweep, const std::string& env,
                         const std::string& planner) {
  const RunResult* best = nullptr;
  for (const RunResult& r : sweep.runs)
    if (r.env == env && r.planner == planner && r.status == RunStatus::kComplete &&
        !r.gt_tum.empty() && (!best || r.seed < best->seed))
      best = &r;
  return best;
}

std::vector<geometry::Point2> thinned_xy(const geometry::Trajectory& t, std::size_t max_points) {
  std::vector<geometry::Point2> out;
  const std::size_t step = std::max<std::size_t>(1, (t.size() + max_points - 1) / max_points);
  for (std::size_t k = 0; k < t.size(); k += step) out.push_back(t.poses[k].translation.head<2>());
  if (!t.empty() && (t.size() - 1) % step != 0) out.push_back(t.poses.back().translation.head<2>());
  return out;
}

void reloc_section(std::ostream& out, const SweepResults& sweep, const EnvironmentAggregate& e) {
  const std::string id = html_id(e.env);
  out << "<h3>Re-localization</h3>\n";
  out << "<table id=\"tab-reloc-" << id << "\"><caption>Queries localized in the built map "
      << "(mean &#177; sample std over seeds) and runs diverged, " << xml_escape(e.env)
      << " (cf. the seed thesis' Tables 6.1 / 6.2)</caption>\n"
      << "<tr><th>planner</th><th>runs complete / listed</th><th>runs with re-localization</th>"
      << "<th># query trajectories localized</th><th>of queries</th><th># runs "
         "diverged</th></tr>\n";
  for (const PlannerAggregate& p : e.planners) {
    out << "<tr><td>" << xml_escape(p.planner) << "</td><td"
        << (p.complete < p.listed ? " class=\"missing\"" : "") << ">" << p.complete << " / "
        << p.listed << "</td>";
    if (p.reloc)
      out << "<td>" << p.reloc->runs << "</td><td>" << pm(p.reloc->localized, 1) << "</td><td>"
          << p.reloc->queries << "</td>";
    else
      out << "<td>0</td><td class=\"note\">re-localization not evaluated</td><td>&#8211;</td>";
    out << "<td>" << p.diverged << "</td></tr>\n";
  }
  out << "</table>\n";

  // Figure 6.1 / 6.5: histogram small multiples with a shared scale.
  double y_max = 0.0;
  for (const PlannerAggregate& p : e.planners)
    if (p.reloc)
      for (const MeanInterval& b : p.reloc->bins) y_max = std::max({y_max, b.mean, b.ci95_high});
  out << "<figure id=\"fig-reloc-hist-" << id << "\"><div class=\"panels\">\n";
  std::vector<std::string> not_evaluated;
  std::string d_thresh;
  for (const PlannerAggregate& p : e.planners) {
    if (!p.reloc) {
      not_evaluated.push_back(p.planner);
      continue;
    }
    BarChart c;
    c.frame = {"svg-reloc-hist-" + id + "-" + html_id(p.planner),
               p.planner + " (" + std::to_string(p.reloc->runs) +
                   (p.reloc->runs == 1 ? " run)" : " runs)"),
               "mean re-localization error [m]",
               "query trajectories",
               320.0,
               240.0};
    c.colour = planner_colour(sweep, p.planner);
    c.y_max = y_max;
    for (std::size_t k = 0; k < p.reloc->bins.size(); ++k) {
      const MeanInterval& b = p.reloc->bins[k];
      c.categories.push_back(bin_label(p.reloc->bin_edges_m, k));
      c.values.push_back(b.mean);
      c.whisker_low.push_back(b.n > 1 ? b.ci95_low : std::nan(""));
      c.whisker_high.push_back(b.n > 1 ? b.ci95_high : std::nan(""));
    }
    out << bar_chart_svg(c);
  }
  for (const RunResult& r : sweep.runs)
    if (r.env == e.env && r.reloc && r.reloc->d_thresh_m > 0 && d_thresh.empty())
      d_thresh = fixed(r.reloc->d_thresh_m, 1);
  out << "</div><figcaption><b>Re-localization error, " << xml_escape(e.env)
      << ".</b> Number of localized query trajectories per bin of their mean re-localization "
         "error; bars are the mean over the seeds, black whiskers the 95 % confidence interval of "
         "that mean (Student's t, n &#8722; 1 degrees of freedom; none for a single run)."
      << (d_thresh.empty() ? "" : " d<sub>thresh</sub> = " + d_thresh + " m.")
      << " (Figures 6.1 / 6.5.)";
  if (!not_evaluated.empty()) {
    out << " <span class=\"note\">Re-localization not evaluated for:";
    for (const std::string& p : not_evaluated) out << ' ' << xml_escape(p);
    out << ".</span>";
  }
  out << "</figcaption></figure>\n";

  // Figure 6.2 / 6.6: localized keyframes per query and planner.
  out << "<figure id=\"fig-heatmap-" << id << "\">\n";
  if (e.heat_map) {
    HeatMapChart h;
    h.frame = {"svg-heatmap-" + id,
               "Localized keyframes per query trajectory, " + e.env,
               "",
               "",
               1200.0,
               60.0 + 26.0 * static_cast<double>(e.heat_map->planners.size()) + 50.0};
    for (std::size_t r = 0; r < e.heat_map->planners.size(); ++r)
      h.row_labels.push_back(e.heat_map->planners[r]);
    h.values = e.heat_map->mean_edges;
    h.column_label = "query id";
    h.value_label = "keyframes";
    out << heat_map_svg(h);
    out << "<figcaption><b>Re-localization correlation, " << xml_escape(e.env)
        << ".</b> Mean over the seeds of the keyframes localized (accepted loop-closure edges, "
           "queries.csv <code>edges</code>) per query trajectory and planner (Figures 6.2 / 6.6)."
        << "</figcaption>\n";
  } else {
    out << "<p class=\"note\">Localized keyframes per query: re-localization not evaluated "
           "(no reloc/queries.csv in any run).</p>\n";
  }
  out << "</figure>\n";
}

// "1217 &#177; 127 (20 / 20)": mean and sample std over the runs that cover
// the fraction, and how many of the runs do.
std::string time_to_fraction_cell(const CoverageAggregate& c) {
  const std::string reached = " (" +
                              std::to_string(c.time_to_fraction ? c.time_to_fraction->n : 0) +
                              " / " + std::to_string(c.runs) + ")";
  return (c.time_to_fraction ? pm(*c.time_to_fraction, 0) : std::string("&#8211;")) + reached;
}

// The share of the free area whose time is compared, in percent ("90").
std::string percent_of(const EnvironmentAggregate& e) {
  for (const PlannerAggregate& p : e.planners)
    if (p.coverage) return fixed(100.0 * p.coverage->coverage_fraction, 0);
  return "?";
}

// Each planner against the baseline, seed by seed: ratio of means and its paired
// bootstrap interval per metric; a verdict only where the interval excludes 1.
void baseline_section(std::ostream& out, const EnvironmentAggregate& e) {
  if (!e.baseline || e.baseline->ratios.empty()) return;
  const BaselineComparison& c = *e.baseline;
  const std::string id = html_id(e.env);
  const std::string level = fixed(100.0 * c.bootstrap.confidence, 0);
  out << "<h3>Against " << xml_escape(c.baseline) << "</h3>\n<table id=\"tab-baseline-" << id
      << "\"><caption>Ratio of means to " << xml_escape(c.baseline)
      << " over the seeds both ran, with its " << level
      << " % paired percentile bootstrap interval (" << c.bootstrap.resamples << " resamples, seed "
      << c.bootstrap.seed << "); higher / lower only where the interval excludes 1; "
      << "time_to_free_area: to " << fixed(100.0 * c.coverage_fraction, 0)
      << " % of the free area, over the seeds where both runs get there (the others are "
         "counted as left out)</caption>\n"
      << "<tr><th>planner</th><th>metric</th><th>seeds</th><th>ratio</th><th>" << level
      << " % interval</th><th>verdict</th></tr>\n";
  for (const BaselineRatio& r : c.ratios) {
    out << "<tr><td>" << xml_escape(r.planner) << "</td><td>" << to_string(r.metric) << "</td><td>"
        << r.pairs
        << (r.short_of_fraction > 0 ? " (" + std::to_string(r.short_of_fraction) + " left out)"
                                    : std::string())
        << "</td>";
    if (r.interval)
      out << "<td>" << fixed(r.interval->ratio, 2) << "&#215;</td><td>" << fixed(r.interval->low, 2)
          << "&#8211;" << fixed(r.interval->high, 2) << "</td>";
    else
      out << "<td>&#8211;</td><td>&#8211;</td>";
    out << "<td>" << to_string(r.verdict) << "</td></tr>\n";
  }
  out << "</table>\n";
}

void ate_section(std::ostream& out, const SweepResults& sweep, const EnvironmentAggregate& e) {
  const std::string id = html_id(e.env);
  out << "<h3>Drift</h3>\n<figure id=\"fig-ate-" << id << "\"><div class=\"panels\">\n";
  BoxPlot translation, rotation;
  const double w = std::max(420.0, 90.0 * static_cast<double>(e.planners.size()) + 80.0);
  translation.frame = {"svg-ate-translation-" + id,
                       "Translation ATE, " + e.env,
                       "planner",
                       "translation RMSE [m]",
                       w,
                       300.0};
  rotation.frame = {"svg-ate-rotation-" + id,
                    "Rotation ATE, " + e.env,
                    "planner",
                    "rotation RMSE [deg]",
                    w,
                    300.0};
  std::string notes;
  for (const PlannerAggregate& p : e.planners) {
    BoxItem t{p.planner, planner_colour(sweep, p.planner), {}, {}};
    BoxItem r = t;
    if (p.ate && p.ate->runs > 0) {
      t.box = p.ate->translation;
      t.values = p.ate->translation_rmse_m;
      r.box = p.ate->rotation;
      r.values = p.ate->rotation_rmse_deg;
    }
    const std::size_t runs = p.ate ? p.ate->runs : 0;
    notes +=
        " " + xml_escape(p.planner) + ": " + std::to_string(runs) + " run" + (runs == 1 ? "" : "s");
    if (p.ate && p.ate->excluded_diverged > 0)
      notes += " (" + std::to_string(p.ate->excluded_diverged) + " diverged, excluded)";
    if (!p.ate) notes += " (ATE not evaluated)";
    notes += ";";
    translation.items.push_back(std::move(t));
    rotation.items.push_back(std::move(r));
  }
  out << box_plot_svg(translation) << box_plot_svg(rotation);
  out << "</div><figcaption><b>Translation and rotation RMSE, " << xml_escape(e.env)
      << ".</b> ATE of each run's estimate (<code>est.tum</code>) against the truth after SE(3) "
         "alignment (<code>ate.json</code>). Boxes: quartiles and median; whiskers: the furthest "
         "run within 1.5 IQR; circles: outliers; dots: the runs. Diverged runs are excluded "
         "(Figures 6.3 / 6.7). Runs:"
      << notes << "</figcaption></figure>\n";
}

void coverage_section(std::ostream& out, const SweepResults& sweep, const EnvironmentAggregate& e) {
  const std::string id = html_id(e.env);
  out << "<h3>Efficiency</h3>\n";
  // Minutes as in the seed thesis, seconds for runs shorter than two minutes.
  double t_end = 0.0;
  for (const PlannerAggregate& p : e.planners)
    if (p.coverage && !p.coverage->t_s.empty()) t_end = std::max(t_end, p.coverage->t_s.back());
  const bool minutes = t_end >= 120.0;
  const double t_unit = minutes ? 60.0 : 1.0;
  const std::string t_label = minutes ? "simulated time [min]" : "simulated time [s]";
  BandChart free, wall;
  free.frame = {"svg-coverage-" + id,
                "Coverage over time, " + e.env,
                t_label,
                "free area covered [%]",
                980.0,
                360.0};
  wall.frame = {"svg-coverage-wall-" + id,
                "Wall coverage over time, " + e.env,
                t_label,
                "wall length seen [%]",
                980.0,
                360.0};
  free.y_scale = wall.y_scale = 100.0;
  bool any_wall = false;
  std::string table;
  for (const PlannerAggregate& p : e.planners) {
    if (!p.coverage) continue;
    const CoverageAggregate& c = *p.coverage;
    BandSeries s{p.planner + " (" + std::to_string(c.runs) + ")",
                 planner_colour(sweep, p.planner),
                 {},
                 c.free_mean,
                 c.free_std};
    for (double t : c.t_s) s.x.push_back(t / t_unit);
    free.series.push_back(s);
    table +=
        "<tr><td>" + xml_escape(p.planner) + "</td><td>" + std::to_string(c.runs) + "</td><td>" +
        fixed(c.t_s.empty() ? 0.0 : c.t_s.back(), 0) + "</td><td>" +
        pm(MeanInterval{c.final_free.n, 100 * c.final_free.mean, 100 * c.final_free.std, 0, 0}, 1) +
        "</td><td>" +
        (c.final_wall ? pm(MeanInterval{c.final_wall->n, 100 * c.final_wall->mean,
                                        100 * c.final_wall->std, 0, 0},
                           1)
                      : std::string("&#8211;")) +
        "</td><td>" + time_to_fraction_cell(c) + "</td></tr>\n";
    if (!c.wall_mean.empty()) {
      any_wall = true;
      s.label = p.planner + " (" + std::to_string(c.final_wall ? c.final_wall->n : 0) + ")";
      s.mean = c.wall_mean;
      s.std = c.wall_std;
      wall.series.push_back(std::move(s));
    }
  }
  out << "<figure id=\"fig-coverage-" << id << "\">" << band_chart_svg(free)
      << "<figcaption><b>Coverage over time, " << xml_escape(e.env)
      << ".</b> Fraction of the plan's free area observed (<code>coverage.csv</code> "
         "free_area_fraction); lines are the mean over the seeds (run count in the legend), the "
         "shaded band &#177; one sample std. A run counts only up to its last row, so the mean "
         "need not increase (Figures 6.4 / 6.8).</figcaption></figure>\n";
  if (any_wall)
    out << "<figure id=\"fig-coverage-wall-" << id << "\">" << band_chart_svg(wall)
        << "<figcaption><b>Wall coverage over time, " << xml_escape(e.env)
        << ".</b> Fraction of the plan's wall length seen (<code>coverage.csv</code> "
           "wall_length_fraction), mean &#177; sample std over the seeds.</figcaption></figure>\n";
  if (!table.empty())
    out << "<table id=\"tab-coverage-" << id << "\"><tr><th>planner</th><th>runs</th>"
        << "<th>last time step [s]</th><th>final free area covered [%]</th>"
        << "<th>final wall length seen [%]</th><th>time to " << percent_of(e)
        << " % of the free area [s], runs that get there</th></tr>\n"
        << table << "</table>\n";
}

void maps_section(std::ostream& out, const SweepResults& sweep, const EnvironmentAggregate& e,
                  const std::map<std::string, EnvironmentMap>& maps, const ReportConfig& config) {
  const std::string id = html_id(e.env);
  out << "<h3>Trajectories</h3>\n<figure id=\"fig-maps-" << id << "\"><div class=\"panels\">\n";
  const auto plan = maps.find(e.env);
  std::string note;
  if (plan == maps.end())
    note = "no plan loaded for " + e.env;
  else if (!plan->second.unavailable.empty())
    note = "plan unavailable: " + plan->second.unavailable;
  for (const PlannerAggregate& p : e.planners) {
    const RunResult* r = map_run(sweep, e.env, p.planner);
    if (!r) continue;
    TrajectoryMap m;
    m.frame.id = "svg-map-" + id + "-" + html_id(p.planner);
    m.frame.title = p.planner + ", seed " + std::to_string(r->seed);
    m.frame.width_px = config.map_width_px;
    if (plan != maps.end()) {
      m.free = plan->second.free;
      m.obstacles = plan->second.obstacles;
    }
    m.paths.push_back({thinned_xy(geometry::read_tum(r->gt_tum.string()), config.max_map_points),
                       "#1f77b4", false, "truth (gt.tum)"});
    if (!r->est_tum.empty())
      m.paths.push_back({thinned_xy(geometry::read_tum(r->est_tum.string()), config.max_map_points),
                         "#d62728", true, "estimate (est.tum)"});
    out << trajectory_map_svg(m);
  }
  out << "</div><figcaption><b>Top-down maps, " << xml_escape(e.env)
      << ".</b> The environment's plan (walls black, obstacles orange) with the true (solid blue) "
         "and estimated (dashed red) trajectory of the lowest complete seed of each planner; the "
         "dot marks the start.";
  if (!note.empty()) out << " <span class=\"note\">" << xml_escape(note) << ".</span>";
  out << "</figcaption></figure>\n";
}

void floorplan_section(std::ostream& out, const SweepResults& sweep,
                       const SweepAggregate& aggregate) {
  out << "<section id=\"floorplan-localization\"><h2>Floor-plan localization</h2>\n";
  std::string rows;
  for (const EnvironmentAggregate& e : aggregate.envs)
    for (const PlannerAggregate& p : e.planners)
      if (p.floorplan)
        rows += "<tr><td>" + xml_escape(e.env) + "</td><td>" + xml_escape(p.planner) + "</td><td>" +
                std::to_string(p.floorplan->runs) + "</td><td>" +
                pm(p.floorplan->floorplan_median, 2) + "</td><td>" +
                pm(p.floorplan->floorplan_rmse, 2) + "</td><td>" +
                pm(p.floorplan->odometry_median, 2) + "</td><td>" +
                pm(p.floorplan->odometry_rmse, 2) + "</td></tr>\n";
  if (rows.empty()) {
    out << "<p id=\"tab-floorplan-loc\" class=\"note\">No run has floor-plan localization "
           "figures (summary.json <code>localization</code>, dafp* planners).</p></section>\n";
    return;
  }
  out << "<table id=\"tab-floorplan-loc\"><tr><th>env</th><th>planner</th><th>runs</th>"
      << "<th>floor plan median [m]</th><th>floor plan RMSE [m]</th>"
      << "<th>odometry median [m]</th><th>odometry RMSE [m]</th></tr>\n"
      << rows << "</table>\n";
  out << "<figure id=\"fig-floorplan-loc\"><div class=\"panels\">\n";
  for (const EnvironmentAggregate& e : aggregate.envs) {
    BoxPlot plot;
    for (const PlannerAggregate& p : e.planners) {
      if (!p.floorplan) continue;
      plot.items.push_back({p.planner + " plan", planner_colour(sweep, p.planner),
                            box_statistics(p.floorplan->floorplan_rmse_m),
                            p.floorplan->floorplan_rmse_m});
      plot.items.push_back({p.planner + " odom", "#7f7f7f",
                            box_statistics(p.floorplan->odometry_rmse_m),
                            p.floorplan->odometry_rmse_m});
    }
    if (plot.items.empty()) continue;
    plot.frame = {"svg-floorplan-loc-" + html_id(e.env),
                  "Floor-plan localization, " + e.env,
                  "planner and source",
                  "translation RMSE [m]",
                  std::max(360.0, 90.0 * static_cast<double>(plot.items.size()) + 80.0),
                  300.0};
    out << box_plot_svg(plot);
  }
  out << "</div><figcaption><b>Floor-plan localization error.</b> Translation RMSE against the "
         "truth of the floor-plan reference (plan) and of the odometry it corrects (odom), per "
         "run, from summary.json <code>localization</code> (Figure 6.9). Boxes as in the drift "
         "figures.</figcaption></figure></section>\n";
}

void runs_section(std::ostream& out, const SweepResults& sweep) {
  out << "<section id=\"runs\"><h2>Runs</h2>\n";
  std::size_t complete = 0;
  std::string missing, no_reloc, no_ate, no_cov;
  for (const RunResult& r : sweep.runs) {
    const std::string name =
        xml_escape(r.env + "/" + r.planner + "/seed " + std::to_string(r.seed));
    if (r.status != RunStatus::kComplete) {
      missing += "<tr><td>" + xml_escape(r.env) + "</td><td>" + xml_escape(r.planner) +
                 "</td><td>" + std::to_string(r.seed) + "</td><td><code>" + xml_escape(r.dir) +
                 "</code></td><td class=\"missing\">" + to_string(r.status) + "</td></tr>\n";
      continue;
    }
    ++complete;
    if (!r.reloc) no_reloc += "<li>" + name + "</li>";
    if (!r.ate) no_ate += "<li>" + name + "</li>";
    if (!r.coverage) no_cov += "<li>" + name + "</li>";
  }
  out << "<p>" << complete << " of " << sweep.runs.size()
      << " listed runs are complete (have <code>DONE</code>).</p>\n";
  out << "<table id=\"tab-runs-missing\"><caption>Runs missing or incomplete (not in any "
         "figure)</caption><tr><th>env</th><th>planner</th><th>seed</th><th>dir</th>"
         "<th>status</th></tr>\n"
      << (missing.empty() ? "<tr><td colspan=\"5\">none</td></tr>\n" : missing) << "</table>\n";
  if (!no_reloc.empty())
    out << "<p class=\"note\">Re-localization not evaluated (no <code>reloc/reloc.json</code>):</p>"
        << "<ul id=\"list-reloc-not-evaluated\">" << no_reloc << "</ul>\n";
  if (!no_ate.empty())
    out << "<p class=\"note\">ATE not evaluated (no <code>ate.json</code>):</p><ul>" << no_ate
        << "</ul>\n";
  if (!no_cov.empty())
    out << "<p class=\"note\">No <code>coverage.csv</code>:</p><ul>" << no_cov << "</ul>\n";
  out << "</section>\n";
}

}  // namespace

std::string report_html(const SweepResults& sweep, const SweepAggregate& aggregate,
                        const std::map<std::string, EnvironmentMap>& maps,
                        const ReportConfig& config) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << xml_escape(config.title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n";
  std::size_t complete = 0;
  for (const RunResult& r : sweep.runs) complete += r.status == RunStatus::kComplete;
  out << "<h1>" << xml_escape(config.title) << "</h1>\n<p>Sweep <code>"
      << xml_escape(sweep.dir.string()) << "</code>: " << sweep.runs.size() << " runs listed, "
      << complete << " complete";
  if (complete < sweep.runs.size())
    out << ", <a class=\"missing\" href=\"#runs\">" << sweep.runs.size() - complete
        << " missing or incomplete</a>";
  std::size_t accepted = 0, false_accepted = 0;
  for (const RunResult& r : sweep.runs) {
    accepted += r.summary.loop_closures_accepted;
    false_accepted += r.summary.false_loop_closures_accepted;
  }
  out << ". Simulation fidelity <code>" << xml_escape(sweep.fidelity) << "</code>; "
      << false_accepted << " of " << accepted
      << " accepted loop closures were false (checked against the truth)";
  out << ". Statistics over seeds: mean, sample standard deviation (n &#8722; 1) and 95 % "
         "confidence intervals of the mean with Student's t quantile. Figure numbers refer to "
         "chapter 6 of the seed thesis.</p>\n<nav><ul>\n";
  for (const EnvironmentAggregate& e : aggregate.envs)
    out << "<li><a href=\"#env-" << html_id(e.env) << "\">" << xml_escape(e.env) << "</a></li>\n";
  out << "<li><a href=\"#floorplan-localization\">floor-plan localization</a></li>\n"
      << "<li><a href=\"#runs\">runs</a></li>\n</ul></nav>\n";
  for (const EnvironmentAggregate& e : aggregate.envs) {
    out << "<section id=\"env-" << html_id(e.env) << "\"><h2>Environment " << xml_escape(e.env)
        << "</h2>\n";
    reloc_section(out, sweep, e);
    baseline_section(out, e);
    ate_section(out, sweep, e);
    coverage_section(out, sweep, e);
    maps_section(out, sweep, e, maps, config);
    out << "</section>\n";
  }
  floorplan_section(out, sweep, aggregate);
  runs_section(out, sweep);
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace fpx::evaluation::report_detail
