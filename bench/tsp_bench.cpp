// TSP solver on TSPLIB instances: found length vs the published optimum,
// wall and CPU time, one core, optionally beside another binary's figures.
//
//   tsp_bench [OUTPUT.md] [--time-limit S] [--max-iterations N] [--seed N]
//             [--extra DIR]... [--baseline FILE.csv]
//             [--kick-max-segment N] [--global-kick-one-in N] [--min-n N]
//             [--neighbours N] [--nearest-candidates] [--lk-max-depth N]
//             [--lk-breadth N]
//
// Instances come from $FPX_DATA_DIR/tsplib (else the FPX_DATA_DIR baked in at
// build time) and from every --extra DIR (also $FPX_TSPLIB_EXTRA, directories
// separated by ':'), each with an optimal_values.csv of lines
// name,dimension,edge_weight_type,optimal_tour_length[,source]. A missing extra
// directory is skipped with a note, so CI without it runs on the shared set.
// --time-limit alone leaves the kick count unbounded, as `fpx tsp` does.
// --baseline FILE.csv (lines name,found,seconds) adds its figures as "old"
// columns. The Markdown table goes to stdout and, when given, to OUTPUT.md.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fpx/coverage/tsp.hpp"
#include "fpx/coverage/tsplib.hpp"

namespace {

namespace fs = std::filesystem;

std::string machine_name() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  return in >> one ? one : "unknown";
}

struct Instance {
  fs::path file;
  std::string name, source;
  long long optimum = 0;
  std::size_t dimension = 0;  // as optimal_values.csv states it [nodes]
};

struct Baseline {
  long long found = 0;
  double seconds = 0.0;
};

struct Row {
  Instance instance;
  std::size_t n = 0;
  long long found = 0;
  double gap_percent = 0.0, seconds = 0.0, cpu_seconds = 0.0;
  std::uint64_t iterations = 0;
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, sep);) out.push_back(field);
  return out;
}

/// The instances listed in dir/optimal_values.csv; `source` when the file has none.
std::vector<Instance> list_instances(const fs::path& dir, const std::string& source) {
  std::ifstream csv(dir / "optimal_values.csv");
  std::vector<Instance> out;
  std::string line;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) {
    const auto f = split(line, ',');
    if (f.size() < 4) continue;
    out.push_back({dir / (f[0] + ".tsp"), f[0], f.size() > 4 ? f[4] : source, std::stoll(f[3]),
                   std::stoull(f[1])});
  }
  return out;
}

std::map<std::string, Baseline> read_baseline(const std::string& path) {
  std::map<std::string, Baseline> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const auto f = split(line, ',');
    if (f.size() >= 3 && !f[1].empty() && std::isdigit(static_cast<unsigned char>(f[1][0])))
      out[f[0]] = {std::stoll(f[1]), std::stod(f[2])};
  }
  return out;
}

Row solve(const Instance& instance, const fpx::coverage::TspConfig& config) {
  const auto inst = fpx::coverage::read_tsplib(instance.file.string());
  const std::clock_t cpu0 = std::clock();
  const auto result = fpx::coverage::solve_tsp_tour(inst.distances(), config);
  Row row;
  row.instance = instance;
  row.cpu_seconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
  row.n = inst.dimension;
  row.found = static_cast<long long>(result.length + 0.5);
  row.gap_percent = 100.0 * double(row.found - instance.optimum) / double(instance.optimum);
  row.seconds = result.seconds;
  row.iterations = result.iterations;
  return row;
}

double gap(long long found, long long optimum) {
  return 100.0 * double(found - optimum) / double(optimum);
}

std::string table(const std::vector<Row>& rows, const std::map<std::string, Baseline>& old) {
  const bool with_old = !old.empty();
  std::ostringstream md;
  md << "| instance | source | n | optimum | found | gap % | seconds | CPU s | kicks |"
     << (with_old ? " old found | old gap % | old seconds |" : "") << "\n"
     << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
     << (with_old ? " ---: | ---: | ---: |" : "") << "\n";
  char buf[512];
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %lld | %lld | %.2f | %.2f | %.2f | %llu |",
                  r.instance.name.c_str(), r.instance.source.c_str(), r.n, r.instance.optimum,
                  r.found, r.gap_percent, r.seconds, r.cpu_seconds,
                  static_cast<unsigned long long>(r.iterations));
    md << buf;
    const auto it = old.find(r.instance.name);
    if (with_old && it != old.end()) {
      std::snprintf(buf, sizeof buf, " %lld | %.2f | %.2f |", it->second.found,
                    gap(it->second.found, r.instance.optimum), it->second.seconds);
      md << buf;
    } else if (with_old) {
      md << " | | |";
    }
    md << "\n";
  }
  return md.str();
}

std::string summary(const std::vector<Row>& rows, const std::map<std::string, Baseline>& old,
                    std::size_t min_n) {
  double sum = 0.0, worst = 0.0, old_sum = 0.0, old_worst = 0.0, slowest = 0.0;
  std::string worst_name, old_worst_name;
  int count = 0, old_count = 0;
  for (const Row& r : rows) {
    if (r.n < min_n) continue;
    ++count;
    sum += r.gap_percent;
    slowest = std::max(slowest, r.seconds);
    if (r.gap_percent >= worst) worst = r.gap_percent, worst_name = r.instance.name;
    const auto it = old.find(r.instance.name);
    if (it == old.end()) continue;
    const double g = gap(it->second.found, r.instance.optimum);
    ++old_count;
    old_sum += g;
    if (g >= old_worst) old_worst = g, old_worst_name = r.instance.name;
  }
  if (count == 0) return {};
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "- %d instances with n >= %zu: mean gap %.3f %%, worst %.2f %% (%s), slowest "
                "%.2f s.\n",
                count, min_n, sum / count, worst, worst_name.c_str(), slowest);
  std::string out = buf;
  if (old_count > 0) {
    std::snprintf(buf, sizeof buf, "  Old: mean gap %.3f %%, worst %.2f %% (%s).\n",
                  old_sum / old_count, old_worst, old_worst_name.c_str());
    out += buf;
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::string output, baseline_path;
  std::vector<std::string> extra_dirs;
  if (const char* env = std::getenv("FPX_TSPLIB_EXTRA"); env && *env) extra_dirs = split(env, ':');
  fpx::coverage::TspConfig config;
  bool iterations_given = false;
  std::size_t min_n = 0;  // skip smaller instances [nodes]
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-iterations" && i + 1 < argc) {
      config.max_iterations = std::stoull(argv[++i]);
      iterations_given = true;
    } else if (a == "--time-limit" && i + 1 < argc) {
      config.time_limit_s = std::stod(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      config.seed = std::stoull(argv[++i]);
    } else if (a == "--kick-max-segment" && i + 1 < argc) {
      config.kick_max_segment = std::stoull(argv[++i]);
    } else if (a == "--global-kick-one-in" && i + 1 < argc) {
      config.global_kick_one_in = std::stoull(argv[++i]);
    } else if (a == "--lk-max-depth" && i + 1 < argc) {
      config.lk_max_depth = std::stoull(argv[++i]);
    } else if (a == "--lk-breadth" && i + 1 < argc) {
      config.lk_breadth = std::stoull(argv[++i]);
    } else if (a == "--nearest-candidates") {
      config.candidates = fpx::coverage::TspCandidates::kNearest;
    } else if (a == "--neighbours" && i + 1 < argc) {
      config.neighbours = std::stoull(argv[++i]);
    } else if (a == "--min-n" && i + 1 < argc) {
      min_n = std::stoull(argv[++i]);
    } else if (a == "--extra" && i + 1 < argc) {
      extra_dirs.push_back(argv[++i]);
    } else if (a == "--baseline" && i + 1 < argc) {
      baseline_path = argv[++i];
    } else {
      output = a;
    }
  }
  if (config.time_limit_s > 0.0 && !iterations_given)
    config.max_iterations = std::numeric_limits<std::uint64_t>::max();
  const char* env = std::getenv("FPX_DATA_DIR");
  const fs::path shared = fs::path(env && *env ? env : FPX_DATA_DIR) / "tsplib";
  if (!fs::exists(shared / "optimal_values.csv")) {
    std::fprintf(stderr, "tsp_bench: no %s\n", (shared / "optimal_values.csv").c_str());
    return 1;
  }
  auto instances = list_instances(shared, "shared");
  for (const auto& dir : extra_dirs) {
    if (!fs::exists(fs::path(dir) / "optimal_values.csv")) {
      std::fprintf(stderr, "tsp_bench: skipping %s (no optimal_values.csv)\n", dir.c_str());
      continue;
    }
    const auto more = list_instances(dir, dir);
    instances.insert(instances.end(), more.begin(), more.end());
  }
  const auto old =
      baseline_path.empty() ? std::map<std::string, Baseline>{} : read_baseline(baseline_path);
  std::vector<Row> rows;
  for (const Instance& instance : instances) {
    if (instance.dimension < min_n) continue;
    rows.push_back(solve(instance, config));
    const Row& r = rows.back();
    std::fprintf(stderr,
                 "%-10s n=%4zu opt=%7lld found=%7lld gap=%5.2f%% %.2fs (%.2f CPU s, %llu kicks)\n",
                 r.instance.name.c_str(), r.n, r.instance.optimum, r.found, r.gap_percent,
                 r.seconds, r.cpu_seconds, static_cast<unsigned long long>(r.iterations));
  }
  std::ostringstream md;
  md << "Machine: " << machine_name() << " (one core; load average " << load_average()
     << " at the end of the run).\n\n"
     << "Settings: time_limit_s = " << config.time_limit_s << ", max_iterations = "
     << (config.max_iterations == std::numeric_limits<std::uint64_t>::max()
             ? std::string("unbounded")
             : std::to_string(config.max_iterations))
     << ", seed = " << config.seed << ", kick_max_segment = " << config.kick_max_segment
     << ", global_kick_one_in = " << config.global_kick_one_in
     << ", neighbours = " << config.neighbours << ", candidates = "
     << (config.candidates == fpx::coverage::TspCandidates::kNearest ? "nearest" : "alpha-nearest")
     << ", lk_max_depth = " << config.lk_max_depth << ", lk_breadth = " << config.lk_breadth
     << ", other TspConfig fields at their defaults.\n\n"
     << table(rows, old) << "\n"
     << summary(rows, old, 0) << summary(rows, old, 100);
  std::cout << md.str();
  if (!output.empty()) {
    std::ofstream out(output);
    out << md.str();
  }
  return 0;
}
