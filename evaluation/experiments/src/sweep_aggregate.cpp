#include "fpx/evaluation/experiments/sweep_aggregate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {

using geometry::InputError;

namespace {

std::string reloc_file(const SweepResults& sweep, const RunResult& r, const char* name) {
  return (sweep.dir / r.dir / "reloc" / name).string();
}

std::optional<RelocAggregate> aggregate_reloc(const SweepResults& sweep,
                                              const std::vector<const RunResult*>& runs) {
  RelocAggregate a;
  std::vector<std::vector<double>> per_bin;
  const RunResult* first = nullptr;
  for (const RunResult* r : runs) {
    if (!r->reloc) continue;
    const RunReloc& rel = *r->reloc;
    if (!first) {
      first = r;
      a.queries = rel.queries;
      a.bin_edges_m = rel.bin_edges_m;
      per_bin.resize(rel.bin_edges_m.size());
    } else if (rel.bin_edges_m != a.bin_edges_m) {
      throw InputError(
          reloc_file(sweep, *r, "reloc.json"),
          "histogram bin edges differ from " + reloc_file(sweep, *first, "reloc.json"));
    } else if (rel.queries != a.queries) {
      throw InputError(reloc_file(sweep, *r, "reloc.json"),
                       std::to_string(rel.queries) + " queries, " +
                           reloc_file(sweep, *first, "reloc.json") + " has " +
                           std::to_string(a.queries));
    }
    ++a.runs;
    a.localized_values.push_back(static_cast<double>(rel.localized));
    for (std::size_t k = 0; k < rel.counts.size(); ++k) per_bin[k].push_back(rel.counts[k]);
  }
  if (a.runs == 0) return std::nullopt;
  a.localized = mean_interval(a.localized_values);
  for (const auto& values : per_bin) a.bins.push_back(mean_interval(values));
  return a;
}

std::optional<AteAggregate> aggregate_ate(const std::vector<const RunResult*>& runs) {
  AteAggregate a;
  for (const RunResult* r : runs) {
    if (!r->ate) continue;
    if (r->summary.diverged) {
      ++a.excluded_diverged;
      continue;
    }
    ++a.runs;
    a.translation_rmse_m.push_back(r->ate->translation_rmse_m);
    a.rotation_rmse_deg.push_back(r->ate->rotation_rmse_deg);
  }
  if (a.runs + a.excluded_diverged == 0) return std::nullopt;
  if (a.runs > 0) {
    a.translation = box_statistics(a.translation_rmse_m);
    a.rotation = box_statistics(a.rotation_rmse_deg);
  }
  return a;
}

// Linear interpolation of (t, v) at `t`; nullopt outside the series' span.
std::optional<double> value_at(const std::vector<double>& ts, const std::vector<double>& vs,
                               double t) {
  if (ts.empty() || t < ts.front() || t > ts.back()) return std::nullopt;
  const auto it = std::lower_bound(ts.begin(), ts.end(), t);
  const auto k = static_cast<std::size_t>(it - ts.begin());
  if (ts[k] == t || k == 0) return vs[k];
  const double w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
  return vs[k - 1] + w * (vs[k] - vs[k - 1]);
}

std::optional<CoverageAggregate> aggregate_coverage(const std::vector<const RunResult*>& runs,
                                                    const AggregateConfig& config) {
  std::vector<const CoverageSeries*> series;
  for (const RunResult* r : runs)
    if (r->coverage && !r->coverage->t_s.empty()) series.push_back(&*r->coverage);
  if (series.empty()) return std::nullopt;
  CoverageAggregate a;
  a.runs = series.size();
  // The union of every run's time steps, thinned evenly to at most max_coverage_points.
  std::vector<double> grid;
  for (const CoverageSeries* s : series) grid.insert(grid.end(), s->t_s.begin(), s->t_s.end());
  std::sort(grid.begin(), grid.end());
  grid.erase(std::unique(grid.begin(), grid.end()), grid.end());
  const std::size_t limit = std::max<std::size_t>(config.max_coverage_points, 2);
  if (grid.size() > limit) {
    std::vector<double> thin;
    for (std::size_t k = 0; k < limit; ++k)
      thin.push_back(grid[k * (grid.size() - 1) / (limit - 1)]);
    grid = std::move(thin);
  }
  bool any_wall = false;
  for (const CoverageSeries* s : series) any_wall |= !s->wall_length_fraction.empty();
  std::vector<double> finals, wall_finals;
  for (const CoverageSeries* s : series) {
    finals.push_back(s->free_area_fraction.back());
    if (!s->wall_length_fraction.empty()) wall_finals.push_back(s->wall_length_fraction.back());
  }
  a.final_free = mean_interval(finals);
  if (!wall_finals.empty()) a.final_wall = mean_interval(wall_finals);
  std::vector<double> times;
  for (const CoverageSeries* s : series)
    if (const auto t = time_to_free_area(*s, config.baseline.coverage_fraction))
      times.push_back(*t);
  a.coverage_fraction = config.baseline.coverage_fraction;
  if (!times.empty()) a.time_to_fraction = mean_interval(times);
  for (double t : grid) {
    std::vector<double> free, wall;
    for (const CoverageSeries* s : series) {
      if (const auto v = value_at(s->t_s, s->free_area_fraction, t)) free.push_back(*v);
      if (!s->wall_length_fraction.empty())
        if (const auto v = value_at(s->t_s, s->wall_length_fraction, t)) wall.push_back(*v);
    }
    if (free.empty()) continue;
    const MeanInterval f = mean_interval(free);
    a.t_s.push_back(t);
    a.n.push_back(f.n);
    a.free_mean.push_back(f.mean);
    a.free_std.push_back(f.std);
    if (any_wall) {
      const MeanInterval w = wall.empty() ? MeanInterval{} : mean_interval(wall);
      a.wall_mean.push_back(wall.empty() ? std::nan("") : w.mean);
      a.wall_std.push_back(wall.empty() ? std::nan("") : w.std);
    }
  }
  return a;
}

std::optional<FloorPlanAggregate> aggregate_floorplan(const std::vector<const RunResult*>& runs) {
  FloorPlanAggregate a;
  for (const RunResult* r : runs) {
    if (!r->summary.localization) continue;
    const FloorPlanLocalization& l = *r->summary.localization;
    ++a.runs;
    a.seeds.push_back(r->seed);
    a.floorplan_median_m.push_back(l.floorplan.median_m);
    a.floorplan_rmse_m.push_back(l.floorplan.rmse_m);
    a.odometry_median_m.push_back(l.odometry.median_m);
    a.odometry_rmse_m.push_back(l.odometry.rmse_m);
  }
  if (a.runs == 0) return std::nullopt;
  a.floorplan_median = mean_interval(a.floorplan_median_m);
  a.floorplan_rmse = mean_interval(a.floorplan_rmse_m);
  a.odometry_median = mean_interval(a.odometry_median_m);
  a.odometry_rmse = mean_interval(a.odometry_rmse_m);
  return a;
}

std::optional<KeyframeHeatMap> heat_map(
    const SweepResults& sweep, const std::vector<std::string>& planners,
    const std::map<std::string, std::vector<const RunResult*>>& complete) {
  KeyframeHeatMap h;
  const RunResult* first = nullptr;
  for (const std::string& p : planners) {
    std::vector<const RunResult*> with;
    for (const RunResult* r : complete.at(p))
      if (r->reloc && !r->reloc->edges_per_query.empty()) with.push_back(r);
    if (with.empty()) continue;
    for (const RunResult* r : with) {
      if (!first) {
        first = r;
        h.queries = r->reloc->edges_per_query.size();
      } else if (r->reloc->edges_per_query.size() != h.queries) {
        throw InputError(reloc_file(sweep, *r, "queries.csv"),
                         std::to_string(r->reloc->edges_per_query.size()) + " queries, " +
                             reloc_file(sweep, *first, "queries.csv") + " has " +
                             std::to_string(h.queries));
      }
    }
    std::vector<double> mean(h.queries, 0.0);
    for (const RunResult* r : with)
      for (std::size_t q = 0; q < h.queries; ++q) mean[q] += r->reloc->edges_per_query[q];
    for (double& v : mean) {
      v /= static_cast<double>(with.size());
      h.max_value = std::max(h.max_value, v);
    }
    h.planners.push_back(p);
    h.runs.push_back(with.size());
    h.mean_edges.push_back(std::move(mean));
  }
  if (h.planners.empty()) return std::nullopt;
  return h;
}

}  // namespace

SweepAggregate aggregate_sweep(const SweepResults& sweep, const AggregateConfig& config) {
  SweepAggregate out;
  for (const std::string& env : sweep.envs) {
    EnvironmentAggregate e;
    e.env = env;
    std::map<std::string, std::vector<const RunResult*>> complete;
    std::vector<std::string> planners;
    for (const std::string& p : sweep.planners) {
      PlannerAggregate a;
      a.planner = p;
      std::vector<const RunResult*>& runs = complete[p];
      for (const RunResult& r : sweep.runs) {
        if (r.env != env || r.planner != p) continue;
        ++a.listed;
        if (r.status != RunStatus::kComplete) continue;
        ++a.complete;
        a.diverged += r.summary.diverged;
        runs.push_back(&r);
      }
      if (a.listed == 0) continue;
      a.reloc = aggregate_reloc(sweep, runs);
      a.ate = aggregate_ate(runs);
      a.coverage = aggregate_coverage(runs, config);
      a.floorplan = aggregate_floorplan(runs);
      planners.push_back(p);
      e.planners.push_back(std::move(a));
    }
    if (e.planners.empty()) continue;
    e.heat_map = heat_map(sweep, planners, complete);
    e.baseline = compare_with_baseline(sweep, env, config.baseline);
    out.envs.push_back(std::move(e));
  }
  return out;
}

}  // namespace fpx::evaluation
