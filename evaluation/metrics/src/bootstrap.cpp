#include "fpx/evaluation/metrics/bootstrap.hpp"

#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "fpx/evaluation/metrics/sample_statistics.hpp"

namespace fpx::evaluation {

namespace {

double mean_of(std::span<const double> v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

// An index uniform in [0, n) from 64 random bits, the same on every standard
// library (unlike std::uniform_int_distribution); the modulo bias is below
// n / 2^64, far under the bootstrap's own Monte Carlo error.
std::size_t draw_index(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>(rng() % n);
}

}  // namespace

void BootstrapConfig::validate() const {
  if (resamples < 100)
    throw std::invalid_argument("bootstrap resamples must be at least 100, got " +
                                std::to_string(resamples));
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("bootstrap confidence must be in (0, 1), got " +
                                std::to_string(confidence));
}

std::optional<RatioInterval> paired_ratio_interval(std::span<const double> a,
                                                   std::span<const double> b,
                                                   const BootstrapConfig& config) {
  config.validate();
  if (a.size() != b.size())
    throw std::invalid_argument("paired bootstrap: " + std::to_string(a.size()) +
                                " values against " + std::to_string(b.size()));
  if (a.empty()) throw std::invalid_argument("paired bootstrap: no pairs");
  const std::size_t n = a.size();
  const double mean_b = mean_of(b);
  if (mean_b == 0.0) return std::nullopt;

  RatioInterval out;
  out.pairs = n;
  out.ratio = mean_of(a) / mean_b;
  std::mt19937_64 rng(config.seed);
  std::vector<double> ratios;
  ratios.reserve(config.resamples);
  for (std::size_t k = 0; k < config.resamples; ++k) {
    double sum_a = 0.0, sum_b = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = draw_index(rng, n);
      sum_a += a[j];
      sum_b += b[j];
    }
    if (sum_b == 0.0) {
      ++out.undefined_resamples;
      continue;
    }
    ratios.push_back(sum_a / sum_b);  // the 1/n of both means cancels
  }
  if (2 * ratios.size() < config.resamples) return std::nullopt;
  out.low = quantile(ratios, 0.5 * (1.0 - config.confidence));
  out.high = quantile(ratios, 0.5 * (1.0 + config.confidence));
  return out;
}

}  // namespace fpx::evaluation
