#include "fpx/evaluation/report/svg_charts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "fpx/geometry/svg.hpp"

namespace fpx::evaluation {

using geometry::xml_escape;

namespace {

constexpr double kFont = 12.0;  // [px]

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

int tick_decimals(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 0;
  const double step = ticks[1] - ticks[0];
  return std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
}

std::string tick_text(double v, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::fabs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

/// The plot rectangle inside the svg and the value-to-pixel mapping of y.
struct Area {
  double left = 60.0, top = 30.0, right = 0.0, bottom = 0.0;  // [px]
  double y_lo = 0.0, y_hi = 1.0;
  double y(double v) const { return bottom - (v - y_lo) / (y_hi - y_lo) * (bottom - top); }
  double width() const { return right - left; }
};

void open_svg(std::ostream& out, const ChartFrame& f) {
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" << xml_escape(f.id) << "\" width=\""
      << num(f.width_px) << "\" height=\"" << num(f.height_px) << "\" viewBox=\"0 0 "
      << num(f.width_px) << ' ' << num(f.height_px) << "\" font-family=\"sans-serif\" font-size=\""
      << kFont << "\">\n";
  out << "<rect x=\"0\" y=\"0\" width=\"" << num(f.width_px) << "\" height=\"" << num(f.height_px)
      << "\" fill=\"#ffffff\"/>\n";
  if (!f.title.empty())
    out << "<text x=\"" << num(f.width_px / 2) << "\" y=\"18\" text-anchor=\"middle\" "
        << "font-weight=\"bold\">" << xml_escape(f.title) << "</text>\n";
}

Area make_area(const ChartFrame& f, double right_margin = 14.0, double bottom_margin = 46.0) {
  Area a;
  a.right = f.width_px - right_margin;
  a.bottom = f.height_px - bottom_margin;
  return a;
}

/// Y ticks, grid lines, the axis box and both axis labels.
void draw_axes(std::ostream& out, const ChartFrame& f, const Area& a,
               const std::vector<double>& ticks) {
  const int decimals = tick_decimals(ticks);
  for (double t : ticks) {
    out << "<line x1=\"" << num(a.left) << "\" y1=\"" << num(a.y(t)) << "\" x2=\"" << num(a.right)
        << "\" y2=\"" << num(a.y(t)) << "\" stroke=\"#e0e0e0\"/>\n";
    out << "<text x=\"" << num(a.left - 5) << "\" y=\"" << num(a.y(t) + 4)
        << "\" text-anchor=\"end\">" << tick_text(t, decimals) << "</text>\n";
  }
  out << "<rect x=\"" << num(a.left) << "\" y=\"" << num(a.top) << "\" width=\"" << num(a.width())
      << "\" height=\"" << num(a.bottom - a.top) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
  if (!f.y_label.empty()) {
    const double cy = (a.top + a.bottom) / 2;
    out << "<text x=\"14\" y=\"" << num(cy)
        << "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " << num(cy) << ")\">"
        << xml_escape(f.y_label) << "</text>\n";
  }
  if (!f.x_label.empty())
    out << "<text x=\"" << num((a.left + a.right) / 2) << "\" y=\"" << num(f.height_px - 8)
        << "\" text-anchor=\"middle\">" << xml_escape(f.x_label) << "</text>\n";
}

void set_range(Area& a, double lo, double hi) {
  if (!(hi > lo)) hi = lo + 1.0;
  const std::vector<double> t = nice_ticks(lo, hi);
  a.y_lo = std::min(lo, t.front());
  a.y_hi = std::max(hi, t.back());
}

std::vector<double> ticks_within(const Area& a) {
  std::vector<double> out;
  for (double t : nice_ticks(a.y_lo, a.y_hi))
    if (t >= a.y_lo - 1e-9 && t <= a.y_hi + 1e-9) out.push_back(t);
  return out;
}

void no_data(std::ostream& out, const Area& a, const std::string& what) {
  out << "<text x=\"" << num((a.left + a.right) / 2) << "\" y=\"" << num((a.top + a.bottom) / 2)
      << "\" text-anchor=\"middle\" fill=\"#888888\">" << xml_escape(what) << "</text>\n";
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {0.0, 1.0};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < 1e-12) hi = lo + 1.0;
  const double raw = (hi - lo) / std::max(target, 1);
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  double step = decade;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * decade;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  const double first = std::floor(lo / step + 1e-9) * step;
  for (double t = first; t <= hi + step * (1 - 1e-9) && ticks.size() < 100; t += step) {
    ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
    if (t >= hi - 1e-9 * step) break;
  }
  return ticks;
}

std::string viridis(double t) {
  // Samples of matplotlib's viridis at 0, 0.125, ..., 1.
  static constexpr std::array<std::array<double, 3>, 9> kStops = {{{68, 1, 84},
                                                                   {71, 44, 122},
                                                                   {59, 81, 139},
                                                                   {44, 113, 142},
                                                                   {33, 144, 141},
                                                                   {39, 173, 129},
                                                                   {92, 200, 99},
                                                                   {170, 220, 50},
                                                                   {253, 231, 37}}};
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 8.0;
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), 7);
  const double w = t - static_cast<double>(k);
  char buf[8];
  int c[3];
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<int>(std::lround(kStops[k][i] + w * (kStops[k + 1][i] - kStops[k][i])));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

std::string bar_chart_svg(const BarChart& c) {
  std::ostringstream out;
  open_svg(out, c.frame);
  Area a = make_area(c.frame);
  double hi = c.y_max;
  if (hi <= 0.0) {
    for (std::size_t k = 0; k < c.values.size(); ++k) {
      hi = std::max(hi, c.values[k]);
      if (k < c.whisker_high.size() && std::isfinite(c.whisker_high[k]))
        hi = std::max(hi, c.whisker_high[k]);
    }
  }
  set_range(a, 0.0, hi > 0.0 ? hi : 1.0);
  draw_axes(out, c.frame, a, ticks_within(a));
  const std::size_t n = c.values.size();
  const double slot = a.width() / static_cast<double>(std::max<std::size_t>(n, 1));
  for (std::size_t k = 0; k < n; ++k) {
    const double cx = a.left + (static_cast<double>(k) + 0.5) * slot;
    const double v = std::max(c.values[k], a.y_lo);
    out << "<rect x=\"" << num(cx - 0.35 * slot) << "\" y=\"" << num(a.y(v)) << "\" width=\""
        << num(0.7 * slot) << "\" height=\"" << num(a.y(a.y_lo) - a.y(v)) << "\" fill=\""
        << xml_escape(c.colour) << "\"><title>" << xml_escape(c.categories[k]) << ": "
        << tick_text(c.values[k], 2) << "</title></rect>\n";
    if (k < c.whisker_low.size() && k < c.whisker_high.size() && std::isfinite(c.whisker_low[k]) &&
        std::isfinite(c.whisker_high[k]) && c.whisker_high[k] > c.whisker_low[k]) {
      const double y0 = a.y(std::max(c.whisker_low[k], a.y_lo));
      const double y1 = a.y(std::min(c.whisker_high[k], a.y_hi));
      out << "<path d=\"M" << num(cx) << ' ' << num(y0) << " V" << num(y1) << " M"
          << num(cx - 0.15 * slot) << ' ' << num(y0) << " H" << num(cx + 0.15 * slot) << " M"
          << num(cx - 0.15 * slot) << ' ' << num(y1) << " H" << num(cx + 0.15 * slot)
          << "\" stroke=\"#000000\" stroke-width=\"1.2\" fill=\"none\"/>\n";
    }
    out << "<text x=\"" << num(cx) << "\" y=\"" << num(a.bottom + 15)
        << "\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(c.categories[k])
        << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string box_plot_svg(const BoxPlot& p) {
  std::ostringstream out;
  open_svg(out, p.frame);
  Area a = make_area(p.frame);
  double lo = 0.0, hi = 0.0;
  bool any = false, negative = false;
  for (const BoxItem& it : p.items) {
    if (it.box.n == 0) continue;
    lo = any ? std::min(lo, it.box.min) : it.box.min;
    hi = any ? std::max(hi, it.box.max) : it.box.max;
    negative |= it.box.min < 0.0;
    any = true;
  }
  if (!negative) lo = 0.0;
  set_range(a, lo, any ? hi + 0.05 * (hi - lo) : 1.0);
  draw_axes(out, p.frame, a, ticks_within(a));
  if (p.items.empty()) no_data(out, a, "no data");
  const double slot = a.width() / static_cast<double>(std::max<std::size_t>(p.items.size(), 1));
  for (std::size_t k = 0; k < p.items.size(); ++k) {
    const BoxItem& it = p.items[k];
    const BoxStatistics& b = it.box;
    const double cx = a.left + (static_cast<double>(k) + 0.5) * slot;
    const double half = std::min(0.3 * slot, 30.0);
    out << "<text x=\"" << num(cx) << "\" y=\"" << num(a.bottom + 15)
        << "\" text-anchor=\"middle\" font-size=\"11\">" << xml_escape(it.label) << "</text>\n";
    if (b.n == 0) {
      out << "<text x=\"" << num(cx) << "\" y=\"" << num((a.top + a.bottom) / 2)
          << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#888888\">no data</text>\n";
      continue;
    }
    out << "<g><title>" << xml_escape(it.label) << ": n=" << b.n << ", median "
        << tick_text(b.median, 3) << ", IQR " << tick_text(b.q1, 3) << "-" << tick_text(b.q3, 3)
        << "</title>\n";
    out << "<path d=\"M" << num(cx) << ' ' << num(a.y(b.whisker_low)) << " V" << num(a.y(b.q1))
        << " M" << num(cx) << ' ' << num(a.y(b.q3)) << " V" << num(a.y(b.whisker_high)) << " M"
        << num(cx - half / 2) << ' ' << num(a.y(b.whisker_low)) << " H" << num(cx + half / 2)
        << " M" << num(cx - half / 2) << ' ' << num(a.y(b.whisker_high)) << " H"
        << num(cx + half / 2) << "\" stroke=\"#000000\" fill=\"none\"/>\n";
    out << "<rect x=\"" << num(cx - half) << "\" y=\"" << num(a.y(b.q3)) << "\" width=\""
        << num(2 * half) << "\" height=\"" << num(std::max(a.y(b.q1) - a.y(b.q3), 0.5))
        << "\" fill=\"" << xml_escape(it.colour) << "\" fill-opacity=\"0.45\" stroke=\""
        << xml_escape(it.colour) << "\" stroke-width=\"1.5\"/>\n";
    out << "<line x1=\"" << num(cx - half) << "\" y1=\"" << num(a.y(b.median)) << "\" x2=\""
        << num(cx + half) << "\" y2=\"" << num(a.y(b.median))
        << "\" stroke=\"#000000\" stroke-width=\"2\"/>\n";
    for (double o : b.outliers)
      out << "<circle cx=\"" << num(cx) << "\" cy=\"" << num(a.y(o))
          << "\" r=\"3.5\" fill=\"none\" stroke=\"#000000\"/>\n";
    for (std::size_t i = 0; i < it.values.size(); ++i) {
      // Deterministic spread so equal values stay visible.
      const double dx = (static_cast<double>(i % 5) - 2.0) * half * 0.25;
      out << "<circle cx=\"" << num(cx + dx) << "\" cy=\"" << num(a.y(it.values[i]))
          << "\" r=\"2\" fill=\"#222222\"/>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string band_chart_svg(const BandChart& c) {
  std::ostringstream out;
  open_svg(out, c.frame);
  const double legend_w = 110.0;
  Area a = make_area(c.frame, legend_w + 14.0);
  double x_lo = 0.0, x_hi = 0.0, hi = c.y_min;
  bool any = false;
  for (const BandSeries& s : c.series)
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      if (!std::isfinite(s.mean[k])) continue;
      x_lo = any ? std::min(x_lo, s.x[k]) : s.x[k];
      x_hi = any ? std::max(x_hi, s.x[k]) : s.x[k];
      const double sd = std::isfinite(s.std[k]) ? s.std[k] : 0.0;
      hi = std::max(hi, (s.mean[k] + sd) * c.y_scale);
      any = true;
    }
  set_range(a, c.y_min, std::isfinite(c.y_max) ? c.y_max : hi);
  draw_axes(out, c.frame, a, ticks_within(a));
  if (!any) {
    no_data(out, a, "no data");
    out << "</svg>\n";
    return out.str();
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1.0;
  const std::vector<double> xt = nice_ticks(x_lo, x_hi, 6);
  const double xa = std::min(x_lo, xt.front()), xb = std::max(x_hi, xt.back());
  auto X = [&](double x) { return a.left + (x - xa) / (xb - xa) * a.width(); };
  const int xd = tick_decimals(xt);
  for (double t : xt) {
    out << "<line x1=\"" << num(X(t)) << "\" y1=\"" << num(a.bottom) << "\" x2=\"" << num(X(t))
        << "\" y2=\"" << num(a.bottom + 4) << "\" stroke=\"#333333\"/>\n<text x=\"" << num(X(t))
        << "\" y=\"" << num(a.bottom + 16) << "\" text-anchor=\"middle\">" << tick_text(t, xd)
        << "</text>\n";
  }
  auto Y = [&](double v) { return a.y(std::clamp(v * c.y_scale, a.y_lo, a.y_hi)); };
  for (const BandSeries& s : c.series) {
    // Runs of finite points are drawn as separate bands and lines.
    std::size_t k = 0;
    while (k < s.x.size()) {
      while (k < s.x.size() && !std::isfinite(s.mean[k])) ++k;
      std::size_t end = k;
      while (end < s.x.size() && std::isfinite(s.mean[end])) ++end;
      if (end > k) {
        out << "<path d=\"";
        for (std::size_t i = k; i < end; ++i)
          out << (i == k ? 'M' : 'L') << num(X(s.x[i])) << ' ' << num(Y(s.mean[i] + s.std[i]))
              << ' ';
        for (std::size_t i = end; i-- > k;)
          out << 'L' << num(X(s.x[i])) << ' ' << num(Y(s.mean[i] - s.std[i])) << ' ';
        out << "Z\" fill=\"" << xml_escape(s.colour)
            << "\" fill-opacity=\"0.18\" stroke=\"none\"/>\n";
        out << "<polyline fill=\"none\" stroke=\"" << xml_escape(s.colour)
            << "\" stroke-width=\"1.8\" points=\"";
        for (std::size_t i = k; i < end; ++i)
          out << num(X(s.x[i])) << ',' << num(Y(s.mean[i])) << ' ';
        out << "\"/>\n";
      }
      k = end;
    }
  }
  double ly = a.top + 8;
  for (const BandSeries& s : c.series) {
    const double lx = a.right + 12;
    out << "<rect x=\"" << num(lx) << "\" y=\"" << num(ly - 6) << "\" width=\"18\" height=\"10\""
        << " fill=\"" << xml_escape(s.colour) << "\" fill-opacity=\"0.3\"/>\n<line x1=\"" << num(lx)
        << "\" y1=\"" << num(ly - 1) << "\" x2=\"" << num(lx + 18) << "\" y2=\"" << num(ly - 1)
        << "\" stroke=\"" << xml_escape(s.colour) << "\" stroke-width=\"2\"/>\n"
        << "<text x=\"" << num(lx + 24) << "\" y=\"" << num(ly + 3) << "\">" << xml_escape(s.label)
        << "</text>\n";
    ly += 18;
  }
  out << "</svg>\n";
  return out.str();
}

std::string heat_map_svg(const HeatMapChart& c) {
  std::ostringstream out;
  open_svg(out, c.frame);
  Area a = make_area(c.frame, 90.0);
  a.left = 80.0;
  std::size_t columns = 0;
  double hi = 0.0;
  for (const auto& row : c.values) {
    columns = std::max(columns, row.size());
    for (double v : row)
      if (std::isfinite(v)) hi = std::max(hi, v);
  }
  const std::size_t rows = c.row_labels.size();
  if (rows == 0 || columns == 0) {
    no_data(out, a, "no data");
    out << "</svg>\n";
    return out.str();
  }
  const std::vector<double> vt = nice_ticks(0.0, hi > 0 ? hi : 1.0, 5);
  const double v_hi = std::max(hi, vt.back());
  const double cw = a.width() / static_cast<double>(columns);
  const double rh = (a.bottom - a.top) / static_cast<double>(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    const double y = a.top + static_cast<double>(r) * rh;
    out << "<text x=\"" << num(a.left - 6) << "\" y=\"" << num(y + rh / 2 + 4)
        << "\" text-anchor=\"end\">" << xml_escape(c.row_labels[r]) << "</text>\n";
    for (std::size_t q = 0; q < columns; ++q) {
      const double v = q < c.values[r].size() ? c.values[r][q] : std::nan("");
      out << "<rect x=\"" << num(a.left + static_cast<double>(q) * cw) << "\" y=\"" << num(y)
          << "\" width=\"" << num(cw + 0.3) << "\" height=\"" << num(rh + 0.3) << "\" fill=\""
          << (std::isfinite(v) ? viridis(v / v_hi) : std::string("#cccccc")) << "\"><title>"
          << xml_escape(c.row_labels[r]) << ", " << xml_escape(c.column_label) << ' ' << q << ": "
          << (std::isfinite(v) ? tick_text(v, 2) : std::string("no data")) << "</title></rect>\n";
    }
  }
  out << "<rect x=\"" << num(a.left) << "\" y=\"" << num(a.top) << "\" width=\"" << num(a.width())
      << "\" height=\"" << num(a.bottom - a.top) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
  const std::vector<double> xt = nice_ticks(0.0, static_cast<double>(columns - 1), 10);
  for (double t : xt) {
    if (t > static_cast<double>(columns - 1) + 1e-9) continue;
    const double x = a.left + (t + 0.5) * cw;
    out << "<line x1=\"" << num(x) << "\" y1=\"" << num(a.bottom) << "\" x2=\"" << num(x)
        << "\" y2=\"" << num(a.bottom + 4) << "\" stroke=\"#333333\"/>\n<text x=\"" << num(x)
        << "\" y=\"" << num(a.bottom + 16) << "\" text-anchor=\"middle\">" << tick_text(t, 0)
        << "</text>\n";
  }
  out << "<text x=\"" << num((a.left + a.right) / 2) << "\" y=\"" << num(c.frame.height_px - 8)
      << "\" text-anchor=\"middle\">" << xml_escape(c.column_label) << "</text>\n";
  // Colour bar.
  const double bx = a.right + 14, bw = 14;
  const int steps = 40;
  const double sh = (a.bottom - a.top) / steps;
  for (int s = 0; s < steps; ++s) {
    const double t = (steps - s - 0.5) / steps;
    out << "<rect x=\"" << num(bx) << "\" y=\"" << num(a.top + s * sh) << "\" width=\"" << bw
        << "\" height=\"" << num(sh + 0.3) << "\" fill=\"" << viridis(t) << "\"/>\n";
  }
  out << "<rect x=\"" << num(bx) << "\" y=\"" << num(a.top) << "\" width=\"" << bw << "\" height=\""
      << num(a.bottom - a.top) << "\" fill=\"none\" stroke=\"#333333\"/>\n";
  const int vd = tick_decimals(vt);
  for (double t : vt) {
    const double y = a.bottom - t / v_hi * (a.bottom - a.top);
    out << "<text x=\"" << num(bx + bw + 4) << "\" y=\"" << num(y + 4) << "\">" << tick_text(t, vd)
        << "</text>\n";
  }
  const double cy = (a.top + a.bottom) / 2, lx = c.frame.width_px - 10;
  out << "<text x=\"" << num(lx) << "\" y=\"" << num(cy) << "\" text-anchor=\"middle\" "
      << "transform=\"rotate(-90 " << num(lx) << ' ' << num(cy) << ")\">"
      << xml_escape(c.value_label) << "</text>\n";
  out << "</svg>\n";
  return out.str();
}

std::string trajectory_map_svg(const TrajectoryMap& m) {
  Eigen::AlignedBox2d box;
  for (const auto& p : m.free) box.extend(geometry::bounding_box(p));
  for (const MapPath& p : m.paths)
    for (const auto& q : p.points) box.extend(q);
  if (box.isEmpty()) box = Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1));
  const double x0 = box.min().x() - m.margin_m, x1 = box.max().x() + m.margin_m;
  const double y0 = box.min().y() - m.margin_m, y1 = box.max().y() + m.margin_m;
  const double top = 28.0, legend = 22.0 * static_cast<double>((m.paths.size() + 1) / 2) + 30.0;
  const double s = m.frame.width_px / (x1 - x0);  // [px/m]
  ChartFrame f = m.frame;
  f.height_px = top + (y1 - y0) * s + legend;
  auto X = [&](double x) { return (x - x0) * s; };
  auto Y = [&](double y) { return top + (y1 - y) * s; };
  std::ostringstream out;
  open_svg(out, f);
  out << "<rect x=\"0\" y=\"" << num(top) << "\" width=\"" << num(f.width_px) << "\" height=\""
      << num((y1 - y0) * s) << "\" fill=\"#b8b8b8\"/>\n";
  auto ring_path = [&](const geometry::Ring& r) {
    std::string d;
    for (std::size_t i = 0; i < r.points.size(); ++i)
      d += (i == 0 ? "M" : "L") + num(X(r.points[i].x())) + ' ' + num(Y(r.points[i].y())) + ' ';
    return d + "Z ";
  };
  for (const auto& p : m.free) {
    out << "<path fill-rule=\"evenodd\" fill=\"#ffffff\" stroke=\"#000000\" stroke-width=\"1.4\" "
           "stroke-linejoin=\"round\" d=\"";
    out << ring_path(p.outer);
    for (const auto& h : p.holes) out << ring_path(h);
    out << "\"/>\n";
  }
  for (const auto& o : m.obstacles)
    out << "<path fill=\"#f0a040\" stroke=\"#8a4a00\" stroke-width=\"0.8\" d=\"" << ring_path(o)
        << "\"/>\n";
  for (const MapPath& p : m.paths) {
    if (p.points.size() < 2) continue;
    out << "<polyline fill=\"none\" stroke=\"" << xml_escape(p.colour)
        << "\" stroke-width=\"1.6\" stroke-linejoin=\"round\""
        << (p.dashed ? " stroke-dasharray=\"5 3\"" : "") << " points=\"";
    for (const auto& q : p.points) out << num(X(q.x())) << ',' << num(Y(q.y())) << ' ';
    out << "\"><title>" << xml_escape(p.label) << "</title></polyline>\n";
    out << "<circle cx=\"" << num(X(p.points.front().x())) << "\" cy=\""
        << num(Y(p.points.front().y())) << "\" r=\"3\" fill=\"" << xml_escape(p.colour) << "\"/>\n";
  }
  // Scale bar and legend below the map.
  const double bar = geometry::scale_bar_length(x1 - x0);
  const double by = Y(y0) + 16;
  out << "<rect x=\"8\" y=\"" << num(by - 5) << "\" width=\"" << num(bar * s)
      << "\" height=\"4\" fill=\"#000000\"/>\n<text x=\"" << num(12 + bar * s) << "\" y=\""
      << num(by) << "\">" << tick_text(bar, bar < 1 ? 1 : 0) << " m</text>\n";
  for (std::size_t k = 0; k < m.paths.size(); ++k) {
    const double lx = 8 + static_cast<double>(k % 2) * (f.width_px / 2);
    const double ly = by + 22 + static_cast<double>(k / 2) * 22;
    out << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly - 4) << "\" x2=\"" << num(lx + 22)
        << "\" y2=\"" << num(ly - 4) << "\" stroke=\"" << xml_escape(m.paths[k].colour)
        << "\" stroke-width=\"2\"" << (m.paths[k].dashed ? " stroke-dasharray=\"5 3\"" : "")
        << "/>\n<text x=\"" << num(lx + 28) << "\" y=\"" << num(ly) << "\">"
        << xml_escape(m.paths[k].label) << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace fpx::evaluation
