#pragma once
// Self-contained SVG charts for reports: bar charts with error whiskers, box
// plots, mean +- std bands over time, heat maps and top-down trajectory maps.
// Every function returns one <svg> element (with the given id) that needs no
// external resource; sizes are in CSS pixels.

#include <limits>
#include <string>
#include <vector>

#include "fpx/evaluation/metrics/sample_statistics.hpp"
#include "fpx/geometry/polygon.hpp"

namespace fpx::evaluation {

/// What every chart has.
struct ChartFrame {
  std::string id;       ///< the svg element's id (unique in the page)
  std::string title;    ///< drawn above the plot
  std::string x_label;  ///< with its unit, e.g. "time [s]"
  std::string y_label;  ///< with its unit
  double width_px = 420.0;
  double height_px = 280.0;
};

/// Bars with optional whiskers (e.g. mean and 95 % CI over seeds).
struct BarChart {
  ChartFrame frame;
  std::vector<std::string> categories;  ///< one label per bar
  std::vector<double> values;
  std::vector<double> whisker_low;   ///< empty, or one per bar (NaN: none)
  std::vector<double> whisker_high;  ///< empty, or one per bar (NaN: none)
  std::string colour = "#1f77b4";
  double y_max = 0.0;  ///< 0: from the data; set it to share the scale across charts
};
std::string bar_chart_svg(const BarChart& chart);

struct BoxItem {
  std::string label;
  std::string colour = "#1f77b4";
  BoxStatistics box;
  std::vector<double> values;  ///< drawn as dots over the box (small samples)
};
struct BoxPlot {
  ChartFrame frame;
  std::vector<BoxItem> items;  ///< items with box.n == 0 are drawn as "no data"
};
std::string box_plot_svg(const BoxPlot& plot);

struct BandSeries {
  std::string label;
  std::string colour = "#1f77b4";
  std::vector<double> x;
  std::vector<double> mean;
  std::vector<double> std;  ///< the band is mean -+ std (NaN points break the line)
};
struct BandChart {
  ChartFrame frame;
  std::vector<BandSeries> series;
  double y_min = 0.0;
  double y_max = std::numeric_limits<double>::quiet_NaN();  ///< NaN: from the data
  double y_scale = 1.0;  ///< values are multiplied by this for display (e.g. 100 for %)
};
std::string band_chart_svg(const BandChart& chart);

struct HeatMapChart {
  ChartFrame frame;
  std::vector<std::string> row_labels;
  std::vector<std::vector<double>> values;  ///< [row][column]; NaN: no data (hatched grey)
  std::string column_label;                 ///< e.g. "query id"
  std::string value_label;                  ///< colour bar label with unit
};
std::string heat_map_svg(const HeatMapChart& chart);

struct MapPath {
  std::vector<geometry::Point2> points;  ///< [m]
  std::string colour = "#1f77b4";
  bool dashed = false;
  std::string label;
};
struct TrajectoryMap {
  ChartFrame frame;                              ///< x/y labels unused
  std::vector<geometry::PolygonWithHoles> free;  ///< walls are the boundaries [m]
  std::vector<geometry::Ring> obstacles;         ///< raised obstacles [m]
  std::vector<MapPath> paths;
  double margin_m = 1.0;  ///< border around the plan [m]
};
std::string trajectory_map_svg(const TrajectoryMap& map);

/// Evenly spaced "nice" (1, 2, 5 x 10^k) tick values covering [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

/// A colour of the viridis map for t in [0, 1], "#rrggbb".
std::string viridis(double t);

}  // namespace fpx::evaluation
