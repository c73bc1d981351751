#include <cmath>
#include <memory>
#include <stdexcept>

#include "fpx/coverage/tsp.hpp"

namespace fpx::coverage {

TspDistances TspDistances::euclidean(std::vector<geometry::Point2> points) {
  auto shared = std::make_shared<const std::vector<geometry::Point2>>(std::move(points));
  const std::size_t n = shared->size();
  return TspDistances(
      n, [shared](std::size_t i, std::size_t j) { return ((*shared)[i] - (*shared)[j]).norm(); });
}

TspDistances TspDistances::matrix(std::size_t n, std::vector<double> row_major) {
  if (row_major.size() != n * n)
    throw std::invalid_argument("TspDistances::matrix: size is not n * n");
  auto shared = std::make_shared<const std::vector<double>>(std::move(row_major));
  return TspDistances(n,
                      [shared, n](std::size_t i, std::size_t j) { return (*shared)[i * n + j]; });
}

TspDistances TspDistances::matrix(std::size_t n, const std::vector<std::int64_t>& row_major) {
  return matrix(n, std::vector<double>(row_major.begin(), row_major.end()));
}

TspDistances TspDistances::function(std::size_t n, Function d) {
  if (!d) throw std::invalid_argument("TspDistances::function: empty callable");
  return TspDistances(n, std::move(d));
}

double tour_length(const TspDistances& distances, const std::vector<std::size_t>& order) {
  if (order.size() < 2) return 0.0;
  double sum = path_length(distances, order);
  return sum + distances(order.back(), order.front());
}

double path_length(const TspDistances& distances, const std::vector<std::size_t>& order) {
  double sum = 0.0;
  for (std::size_t i = 1; i < order.size(); ++i) sum += distances(order[i - 1], order[i]);
  return sum;
}

bool is_permutation_of_nodes(const std::vector<std::size_t>& order, std::size_t n) {
  if (order.size() != n) return false;
  std::vector<char> seen(n, 0);
  for (std::size_t v : order) {
    if (v >= n || seen[v]) return false;
    seen[v] = 1;
  }
  return true;
}

}  // namespace fpx::coverage
