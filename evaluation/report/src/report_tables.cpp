// summary.json and the CSV tables of `fpx report`.

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "report_parts.hpp"

namespace fpx::evaluation::report_detail {

using nlohmann::ordered_json;

namespace {

ordered_json interval_json(const MeanInterval& m) {
  return {{"n", m.n},
          {"mean", m.mean},
          {"std", m.std},
          {"ci95_low", m.ci95_low},
          {"ci95_high", m.ci95_high}};
}

ordered_json box_json(const BoxStatistics& b) {
  return {{"n", b.n},
          {"min", b.min},
          {"q1", b.q1},
          {"median", b.median},
          {"q3", b.q3},
          {"max", b.max},
          {"whisker_low", b.whisker_low},
          {"whisker_high", b.whisker_high},
          {"outliers", b.outliers}};
}

ordered_json nullable(const std::vector<double>& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr));
  return a;
}

std::string cell(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// Every planner against the baseline: one row per (environment, planner, metric).
std::string baseline_csv(const SweepAggregate& aggregate) {
  std::string csv =
      "env,baseline,planner,metric,pairs,ratio,low,high,confidence,verdict,short_of_fraction\n";
  for (const EnvironmentAggregate& e : aggregate.envs) {
    if (!e.baseline) continue;
    for (const BaselineRatio& r : e.baseline->ratios) {
      csv += csv_text(e.env) + ',' + csv_text(e.baseline->baseline) + ',' + csv_text(r.planner) +
             ',' + to_string(r.metric) + ',' + std::to_string(r.pairs) + ',';
      if (r.interval)
        csv += cell(r.interval->ratio) + ',' + cell(r.interval->low) + ',' +
               cell(r.interval->high) + ',';
      else
        csv += ",,,";
      csv += cell(e.baseline->bootstrap.confidence) + ',' + to_string(r.verdict) + ',' +
             std::to_string(r.short_of_fraction) + '\n';
    }
  }
  return csv;
}

ordered_json baseline_json(const BaselineComparison& c) {
  ordered_json ratios = ordered_json::array();
  for (const BaselineRatio& r : c.ratios) {
    ordered_json rj{{"planner", r.planner},
                    {"metric", to_string(r.metric)},
                    {"pairs", r.pairs},
                    {"short_of_fraction", r.short_of_fraction},
                    {"verdict", to_string(r.verdict)}};
    if (r.interval) {
      rj["ratio"] = r.interval->ratio;
      rj["low"] = r.interval->low;
      rj["high"] = r.interval->high;
      rj["undefined_resamples"] = r.interval->undefined_resamples;
    }
    ratios.push_back(std::move(rj));
  }
  return {{"planner", c.baseline},
          {"method",
           "paired percentile bootstrap of the ratio of means over the seeds both planners ran"},
          {"resamples", c.bootstrap.resamples},
          {"confidence", c.bootstrap.confidence},
          {"seed", c.bootstrap.seed},
          {"coverage_fraction", c.coverage_fraction},
          {"ratios", std::move(ratios)}};
}

}  // namespace

std::string summary_json(const SweepResults& sweep, const SweepAggregate& aggregate) {
  ordered_json j;
  j["format"] = "fpx-report";
  j["version"] = 1;
  j["sweep"] = sweep.dir.string();
  j["fidelity"] = sweep.fidelity;
  std::size_t accepted = 0, false_accepted = 0;
  for (const RunResult& r : sweep.runs) {
    accepted += r.summary.loop_closures_accepted;
    false_accepted += r.summary.false_loop_closures_accepted;
  }
  j["loop_closures"] = {{"accepted", accepted}, {"false_accepted", false_accepted}};
  j["statistics"] =
      "over seeds: mean, sample std (ddof 1), 95 % CI of the mean with Student's t quantile; "
      "box plots: numpy linear quartiles, whiskers 1.5 IQR; ATE boxes exclude diverged runs";
  ordered_json runs = ordered_json::array();
  std::size_t complete = 0;
  for (const RunResult& r : sweep.runs) {
    complete += r.status == RunStatus::kComplete;
    ordered_json e{{"env", r.env},
                   {"planner", r.planner},
                   {"seed", r.seed},
                   {"dir", r.dir},
                   {"status", to_string(r.status)}};
    if (r.status == RunStatus::kComplete) {
      e["diverged"] = r.summary.diverged;
      e["ate_evaluated"] = r.ate.has_value();
      e["reloc_evaluated"] = r.reloc.has_value();
    }
    runs.push_back(std::move(e));
  }
  j["runs_listed"] = sweep.runs.size();
  j["runs_complete"] = complete;
  j["runs"] = std::move(runs);
  ordered_json envs = ordered_json::array();
  for (const EnvironmentAggregate& e : aggregate.envs) {
    ordered_json env{{"env", e.env}};
    ordered_json planners = ordered_json::array();
    for (const PlannerAggregate& p : e.planners) {
      ordered_json pj{{"planner", p.planner},
                      {"runs_listed", p.listed},
                      {"runs_complete", p.complete},
                      {"runs_diverged", p.diverged}};
      if (p.reloc) {
        const RelocAggregate& r = *p.reloc;
        ordered_json bins = ordered_json::array();
        for (const MeanInterval& b : r.bins) bins.push_back(interval_json(b));
        pj["reloc"] = {{"runs", r.runs},
                       {"queries", r.queries},
                       {"localized_per_run", r.localized_values},
                       {"localized", interval_json(r.localized)},
                       {"histogram", {{"bin_edges_m", r.bin_edges_m}, {"bins", bins}}}};
      } else {
        pj["reloc"] = nullptr;
      }
      if (p.ate) {
        const AteAggregate& a = *p.ate;
        pj["ate"] = {{"runs", a.runs},
                     {"excluded_diverged", a.excluded_diverged},
                     {"translation_rmse_m_per_run", a.translation_rmse_m},
                     {"rotation_rmse_deg_per_run", a.rotation_rmse_deg}};
        if (a.runs > 0) {
          pj["ate"]["translation_rmse_m"] = box_json(a.translation);
          pj["ate"]["rotation_rmse_deg"] = box_json(a.rotation);
        }
      } else {
        pj["ate"] = nullptr;
      }
      if (p.coverage) {
        const CoverageAggregate& c = *p.coverage;
        pj["coverage"] = {
            {"runs", c.runs},
            {"final_free_area_fraction", interval_json(c.final_free)},
            {"final_wall_length_fraction",
             c.final_wall ? interval_json(*c.final_wall) : ordered_json(nullptr)},
            {"coverage_fraction", c.coverage_fraction},
            {"time_to_fraction_s",
             c.time_to_fraction ? interval_json(*c.time_to_fraction) : ordered_json(nullptr)},
            {"curve",
             {{"t_s", c.t_s},
              {"n", c.n},
              {"free_mean", c.free_mean},
              {"free_std", c.free_std},
              {"wall_mean", nullable(c.wall_mean)},
              {"wall_std", nullable(c.wall_std)}}}};
      } else {
        pj["coverage"] = nullptr;
      }
      if (p.floorplan) {
        const FloorPlanAggregate& f = *p.floorplan;
        pj["floorplan_localization"] = {
            {"runs", f.runs},
            {"seeds", f.seeds},
            {"floorplan_translation_median_m", interval_json(f.floorplan_median)},
            {"floorplan_translation_rmse_m", interval_json(f.floorplan_rmse)},
            {"odometry_translation_median_m", interval_json(f.odometry_median)},
            {"odometry_translation_rmse_m", interval_json(f.odometry_rmse)},
            {"floorplan_translation_rmse_m_per_run", f.floorplan_rmse_m},
            {"odometry_translation_rmse_m_per_run", f.odometry_rmse_m}};
      }
      planners.push_back(std::move(pj));
    }
    env["planners"] = std::move(planners);
    if (e.heat_map) {
      env["localized_keyframes"] = {{"queries", e.heat_map->queries},
                                    {"planners", e.heat_map->planners},
                                    {"runs", e.heat_map->runs},
                                    {"mean_edges", e.heat_map->mean_edges}};
    } else {
      env["localized_keyframes"] = nullptr;
    }
    env["baseline"] = e.baseline ? baseline_json(*e.baseline) : ordered_json(nullptr);
    envs.push_back(std::move(env));
  }
  j["environments"] = std::move(envs);
  return j.dump(2) + "\n";
}

std::vector<ReportFile> csv_tables(const SweepResults& sweep, const SweepAggregate& aggregate) {
  std::string runs = "env,planner,seed,dir,status,diverged,ate_evaluated,reloc_evaluated\n";
  for (const RunResult& r : sweep.runs) {
    runs += csv_text(r.env) + ',' + csv_text(r.planner) + ',' + std::to_string(r.seed) + ',' +
            csv_text(r.dir) + ',' + to_string(r.status) + ',';
    if (r.status == RunStatus::kComplete)
      runs += std::to_string(r.summary.diverged) + ',' + std::to_string(r.ate.has_value()) + ',' +
              std::to_string(r.reloc.has_value());
    else
      runs += ",,";
    runs += '\n';
  }
  std::string localized =
      "env,planner,runs_listed,runs_complete,runs_diverged,runs_reloc,queries,localized_mean,"
      "localized_std,localized_ci95_low,localized_ci95_high\n";
  std::string histogram = "env,planner,bin_low_m,bin_high_m,runs,mean,std,ci95_low,ci95_high\n";
  std::string heat = "env,planner,query,runs,mean_edges\n";
  std::string ate = "env,planner,seed,diverged,translation_rmse_m,rotation_rmse_deg\n";
  std::string ate_box =
      "env,planner,metric,n,excluded_diverged,min,q1,median,q3,max,whisker_low,whisker_high,"
      "outliers\n";
  std::string cov_final =
      "env,planner,runs,free_area_fraction_mean,free_area_fraction_std,"
      "wall_length_fraction_mean,wall_length_fraction_std,coverage_fraction,"
      "runs_reaching_fraction,time_to_fraction_mean_s,time_to_fraction_std_s\n";
  std::string cov_curve = "env,planner,t_s,runs,free_mean,free_std,wall_mean,wall_std\n";
  std::string floorplan =
      "env,planner,seed,floorplan_median_m,floorplan_rmse_m,odometry_median_m,odometry_rmse_m\n";
  for (const EnvironmentAggregate& e : aggregate.envs) {
    const std::string ep = csv_text(e.env) + ',';
    for (const PlannerAggregate& p : e.planners) {
      const std::string key = ep + csv_text(p.planner) + ',';
      localized += key + std::to_string(p.listed) + ',' + std::to_string(p.complete) + ',' +
                   std::to_string(p.diverged) + ',';
      if (p.reloc) {
        const RelocAggregate& r = *p.reloc;
        localized += std::to_string(r.runs) + ',' + std::to_string(r.queries) + ',' +
                     cell(r.localized.mean) + ',' + cell(r.localized.std) + ',' +
                     cell(r.localized.ci95_low) + ',' + cell(r.localized.ci95_high) + '\n';
        for (std::size_t k = 0; k < r.bins.size(); ++k) {
          const MeanInterval& b = r.bins[k];
          histogram += key + cell(r.bin_edges_m[k]) + ',' +
                       (k + 1 < r.bin_edges_m.size() ? cell(r.bin_edges_m[k + 1]) : "") + ',' +
                       std::to_string(r.runs) + ',' + cell(b.mean) + ',' + cell(b.std) + ',' +
                       cell(b.ci95_low) + ',' + cell(b.ci95_high) + '\n';
        }
      } else {
        localized += "0,,,,,\n";
      }
      if (p.ate && p.ate->runs > 0) {
        const AteAggregate& a = *p.ate;
        for (int m = 0; m < 2; ++m) {
          const BoxStatistics& b = m == 0 ? a.translation : a.rotation;
          std::string outliers;
          for (double o : b.outliers) outliers += (outliers.empty() ? "" : " ") + cell(o);
          ate_box += key + (m == 0 ? "translation_rmse_m," : "rotation_rmse_deg,") +
                     std::to_string(b.n) + ',' + std::to_string(a.excluded_diverged) + ',' +
                     cell(b.min) + ',' + cell(b.q1) + ',' + cell(b.median) + ',' + cell(b.q3) +
                     ',' + cell(b.max) + ',' + cell(b.whisker_low) + ',' + cell(b.whisker_high) +
                     ',' + outliers + '\n';
        }
      }
      if (p.coverage) {
        const CoverageAggregate& c = *p.coverage;
        cov_final += key + std::to_string(c.runs) + ',' + cell(c.final_free.mean) + ',' +
                     cell(c.final_free.std) + ',' +
                     (c.final_wall ? cell(c.final_wall->mean) + ',' + cell(c.final_wall->std)
                                   : std::string(",")) +
                     ',' + cell(c.coverage_fraction) + ',' +
                     std::to_string(c.time_to_fraction ? c.time_to_fraction->n : 0) + ',' +
                     (c.time_to_fraction
                          ? cell(c.time_to_fraction->mean) + ',' + cell(c.time_to_fraction->std)
                          : std::string(",")) +
                     '\n';
        for (std::size_t k = 0; k < c.t_s.size(); ++k)
          cov_curve += key + cell(c.t_s[k]) + ',' + std::to_string(c.n[k]) + ',' +
                       cell(c.free_mean[k]) + ',' + cell(c.free_std[k]) + ',' +
                       (c.wall_mean.empty() ? std::string(",")
                                            : cell(c.wall_mean[k]) + ',' + cell(c.wall_std[k])) +
                       '\n';
      }
    }
    if (e.heat_map)
      for (std::size_t r = 0; r < e.heat_map->planners.size(); ++r)
        for (std::size_t q = 0; q < e.heat_map->queries; ++q)
          heat += ep + csv_text(e.heat_map->planners[r]) + ',' + std::to_string(q) + ',' +
                  std::to_string(e.heat_map->runs[r]) + ',' + cell(e.heat_map->mean_edges[r][q]) +
                  '\n';
  }
  for (const RunResult& r : sweep.runs) {
    if (r.status != RunStatus::kComplete) continue;
    const std::string key =
        csv_text(r.env) + ',' + csv_text(r.planner) + ',' + std::to_string(r.seed) + ',';
    if (r.ate)
      ate += key + std::to_string(r.summary.diverged) + ',' + cell(r.ate->translation_rmse_m) +
             ',' + cell(r.ate->rotation_rmse_deg) + '\n';
    if (r.summary.localization) {
      const FloorPlanLocalization& l = *r.summary.localization;
      floorplan += key + cell(l.floorplan.median_m) + ',' + cell(l.floorplan.rmse_m) + ',' +
                   cell(l.odometry.median_m) + ',' + cell(l.odometry.rmse_m) + '\n';
    }
  }
  return {{"runs.csv", runs},
          {"reloc_localized.csv", localized},
          {"reloc_histogram.csv", histogram},
          {"reloc_heatmap.csv", heat},
          {"ate.csv", ate},
          {"ate_boxes.csv", ate_box},
          {"coverage_final.csv", cov_final},
          {"coverage_curve.csv", cov_curve},
          {"floorplan_localization.csv", floorplan},
          {"baseline_ratios.csv", baseline_csv(aggregate)}};
}

}  // namespace fpx::evaluation::report_detail
