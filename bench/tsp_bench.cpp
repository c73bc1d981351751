// TSP solver on the TSPLIB instances of the shared data: found length vs the
// published optimum, and time, one core.
//
//   tsp_bench [OUTPUT.md] [--max-iterations N] [--time-limit S] [--seed N]
//
// Instances come from $FPX_DATA_DIR/tsplib (else the FPX_DATA_DIR baked in at
// build time), optima from its optimal_values.csv. The Markdown table goes to
// stdout and, when given, to OUTPUT.md.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fpx/coverage/tsp.hpp"
#include "fpx/coverage/tsplib.hpp"

namespace {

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

struct Row {
  std::string name;
  std::size_t n = 0;
  long long optimum = 0;
  long long found = 0;
  double gap_percent = 0.0;
  double seconds = 0.0;
  std::uint64_t iterations = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string output;
  fpx::coverage::TspConfig config;
  config.time_limit_s = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--max-iterations" && i + 1 < argc) {
      config.max_iterations = std::stoull(argv[++i]);
    } else if (a == "--time-limit" && i + 1 < argc) {
      config.time_limit_s = std::stod(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      config.seed = std::stoull(argv[++i]);
    } else {
      output = a;
    }
  }
  const char* env = std::getenv("FPX_DATA_DIR");
  const std::filesystem::path dir =
      std::filesystem::path(env && *env ? env : FPX_DATA_DIR) / "tsplib";
  std::ifstream csv(dir / "optimal_values.csv");
  if (!csv) {
    std::fprintf(stderr, "tsp_bench: no %s\n", (dir / "optimal_values.csv").c_str());
    return 1;
  }
  std::vector<Row> rows;
  std::string line;
  std::getline(csv, line);  // header: name,dimension,edge_weight_type,optimal_tour_length
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string name, dim, type, opt;
    if (!std::getline(fields, name, ',') || !std::getline(fields, dim, ',') ||
        !std::getline(fields, type, ',') || !std::getline(fields, opt, ','))
      continue;
    const auto inst = fpx::coverage::read_tsplib((dir / (name + ".tsp")).string());
    const auto result = fpx::coverage::solve_tsp_tour(inst.distances(), config);
    Row row;
    row.name = name;
    row.n = inst.dimension;
    row.optimum = std::stoll(opt);
    row.found = static_cast<long long>(result.length + 0.5);
    row.gap_percent = 100.0 * double(row.found - row.optimum) / double(row.optimum);
    row.seconds = result.seconds;
    row.iterations = result.iterations;
    rows.push_back(row);
    std::fprintf(stderr, "%-10s n=%4zu opt=%7lld found=%7lld gap=%5.2f%% %.2fs (%llu kicks)\n",
                 name.c_str(), row.n, row.optimum, row.found, row.gap_percent, row.seconds,
                 static_cast<unsigned long long>(row.iterations));
  }
  std::ostringstream md;
  md << "# TSP solver on TSPLIB\n\n"
     << "Machine: " << machine_name() << " (one core; load average " << load_average()
     << " from other jobs while it ran, so the seconds are upper bounds).\n\n"
     << "Settings: max_iterations = " << config.max_iterations
     << ", time_limit_s = " << config.time_limit_s << ", seed = " << config.seed
     << ", neighbours = " << config.neighbours << ". Produced by `tsp_bench`.\n\n"
     << "| instance | n | optimum | found | gap % | seconds | kicks |\n"
     << "| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  double gap_sum = 0.0, worst_s = 0.0;
  int counted = 0;
  char buf[256];
  for (const Row& r : rows) {
    std::snprintf(buf, sizeof buf, "| %s | %zu | %lld | %lld | %.2f | %.2f | %llu |\n",
                  r.name.c_str(), r.n, r.optimum, r.found, r.gap_percent, r.seconds,
                  static_cast<unsigned long long>(r.iterations));
    md << buf;
    if (r.n >= 50 && r.n <= 1000) {
      gap_sum += r.gap_percent;
      worst_s = std::max(worst_s, r.seconds);
      ++counted;
    }
  }
  if (counted > 0) {
    std::snprintf(buf, sizeof buf,
                  "\nMean gap over the %d instances with 50..1000 nodes: %.2f %%; slowest: %.2f "
                  "s.\n",
                  counted, gap_sum / counted, worst_s);
    md << buf;
  }
  std::cout << md.str();
  if (!output.empty()) {
    std::ofstream out(output);
    out << md.str();
  }
  return 0;
}
