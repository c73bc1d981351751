#include "fpx/evaluation/experiments/sweep_grid.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>

#include "fpx/geometry/input_error.hpp"

namespace fpx::evaluation {

namespace {

using geometry::InputError;

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = text.find(separator, begin);
    items.push_back(text.substr(begin, end == std::string::npos ? end : end - begin));
    if (end == std::string::npos) return items;
    begin = end + 1;
  }
}

std::uint64_t parse_seed(const std::string& item, const std::string& whole) {
  std::uint64_t value = 0;
  const char* end = item.data() + item.size();
  const auto [ptr, ec] = std::from_chars(item.data(), end, value);
  if (item.empty() || ec != std::errc() || ptr != end)
    throw InputError("--seeds", "'" + whole + "' is not a seed list (like 1-5, 3 or 1,3,5)");
  return value;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const std::string& item : split(text, ',')) {
    const std::size_t dash = item.find('-');
    const std::uint64_t first = parse_seed(item.substr(0, dash), text);
    const std::uint64_t last =
        dash == std::string::npos ? first : parse_seed(item.substr(dash + 1), text);
    if (last < first)
      throw InputError("--seeds", "'" + item + "' is a reversed range (write " +
                                      std::to_string(last) + "-" + std::to_string(first) + ")");
    if (last - first >= 100000)
      throw InputError("--seeds", "'" + item + "' has more than 100000 seeds");
    for (std::uint64_t s = first;; ++s) {
      if (!seen.insert(s).second)
        throw InputError("--seeds", "'" + text + "' lists seed " + std::to_string(s) + " twice");
      seeds.push_back(s);
      if (s == last) break;
    }
  }
  return seeds;
}

std::vector<std::string> parse_name_list(const std::string& text,
                                         const std::vector<std::string>& available,
                                         const std::string& what, const std::string& option) {
  if (text == "all") {
    if (available.empty()) throw InputError(option, "no " + what + " is available for 'all'");
    return available;
  }
  std::vector<std::string> names;
  for (const std::string& name : split(text, ',')) {
    if (name.empty()) throw InputError(option, "'" + text + "' has an empty " + what + " name");
    if (std::find(available.begin(), available.end(), name) == available.end())
      throw InputError(option,
                       "unknown " + what + " '" + name + "' (known: " + joined(available) + ")");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw InputError(option, "'" + text + "' lists " + what + " '" + name + "' twice");
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> list_yaml_stems(const std::filesystem::path& dir) {
  std::vector<std::string> stems;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml")
      stems.push_back(entry.path().stem().string());
  std::sort(stems.begin(), stems.end());
  return stems;
}

double parse_duration_s(const std::string& text, const std::string& option) {
  const std::string message = "'" + text + "' must look like 30m, 90s, 1h or 1800";
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc()) throw InputError(option, message);
  const std::string unit(ptr, end);
  const double scale = unit.empty() || unit == "s" ? 1.0
                       : unit == "m"               ? 60.0
                       : unit == "h"               ? 3600.0
                                                   : -1.0;
  if (scale < 0.0 || !(value > 0.0) || !std::isfinite(value)) throw InputError(option, message);
  return value * scale;
}

std::optional<double> default_duration_s(const std::string& env) {
  if (env == "maze") return 1800.0;
  if (env == "warehouse") return 1200.0;
  return std::nullopt;
}

std::string run_dir_name(const std::string& env, const std::string& planner, std::uint64_t seed) {
  return "runs/" + env + "/" + planner + "/seed-" + std::to_string(seed);
}

std::vector<SweepRun> expand_grid(const SweepGrid& grid) {
  std::vector<SweepRun> runs;
  for (const auto& env : grid.envs)
    for (const auto& planner : grid.planners)
      for (const std::uint64_t seed : grid.seeds)
        runs.push_back({env, planner, seed, run_dir_name(env, planner, seed)});
  return runs;
}

}  // namespace fpx::evaluation
