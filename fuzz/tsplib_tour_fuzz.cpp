// Fuzzes coverage::parse_tsplib_tour: a TSPLIB .tour file; an accepted tour is a permutation.
#include <sstream>
#include <vector>

#include "fpx/coverage/tsplib.hpp"
#include "targets.hpp"

namespace fpx::fuzz {

void run_tsplib_tour(std::string_view input) {
  std::istringstream in{std::string(input)};
  expect_success_or_input_error([&] {
    const coverage::TsplibTour tour = coverage::parse_tsplib_tour(in, "fuzz.tour");
    std::vector<char> seen(tour.order.size(), 0);
    for (const std::size_t v : tour.order) {
      check(v < seen.size() && !seen[v], "not a permutation of 0..n-1");
      seen[v] = 1;
    }
  });
}

}  // namespace fpx::fuzz
