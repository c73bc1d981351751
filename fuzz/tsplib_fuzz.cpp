// Fuzzes coverage::parse_tsplib: a TSPLIB .tsp instance; its distances must be defined.
#include <algorithm>
#include <sstream>

#include "fpx/coverage/tsplib.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

namespace {

void check_usable(const coverage::TsplibInstance& tsp) {
  const std::size_t n = tsp.dimension;
  check(n >= 1, "no nodes");
  if (tsp.weight_type == coverage::TsplibWeightType::kExplicit)
    check(tsp.weights.size() == n * n, "weights are not a dimension^2 matrix");
  else
    check(tsp.coords.size() == n, "coordinates are not one per node");
  for (const auto& p : tsp.coords) check_finite(p, "node");
  // A few distances, as the solver asks for them: defined and non-negative.
  const std::size_t k = std::min<std::size_t>(n, 8);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) check(tsp.distance(i, n - 1 - j) >= 0, "negative distance");
}

}  // namespace

void run_tsplib(std::string_view input) {
  std::istringstream in{std::string(input)};
  expect_success_or_input_error([&] { check_usable(coverage::parse_tsplib(in, "fuzz.tsp")); });
}

}  // namespace fpx::fuzz
