#pragma once
// Bag-of-words matching of two views: the pairs of measurements whose
// appearance word occurs exactly once in each (a word seen twice in one view
// is ambiguous, as a descriptor failing the ratio test), and an inverted
// index that ranks stored views by the words they share with a query. The
// loop closure of the simulated SLAM and the re-localization metric both
// match places this way.

#include <algorithm>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

namespace fpx::geometry {

/// (i, j) index pairs: words[a][i] == words[b][j], unique in both, ordered by word.
std::vector<std::pair<std::size_t, std::size_t>> match_unique_words(
    std::span<const std::uint32_t> a, std::span<const std::uint32_t> b);

/// Inverted index word -> views (added in increasing view order).
class WordIndex {
 public:
  /// Adds view `view` (> every view added before) with its words (repeats count once).
  void add(std::uint32_t view, std::span<const std::uint32_t> words);
  /// Shared distinct words per stored view with `words`, for views v with
  /// accept(v); returns (view, count) pairs with count >= min_shared, most
  /// shared first (ties: the older view first).
  template <typename Accept>
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranked(std::span<const std::uint32_t> words,
                                                              std::size_t min_shared,
                                                              Accept accept) const;

 private:
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> views_of_word_;
  std::vector<std::uint32_t> distinct(std::span<const std::uint32_t> words) const;
};

template <typename Accept>
std::vector<std::pair<std::uint32_t, std::uint32_t>> WordIndex::ranked(
    std::span<const std::uint32_t> words, std::size_t min_shared, Accept accept) const {
  std::unordered_map<std::uint32_t, std::uint32_t> counts;
  for (const std::uint32_t w : distinct(words)) {
    const auto it = views_of_word_.find(w);
    if (it == views_of_word_.end()) continue;
    for (const std::uint32_t v : it->second)
      if (accept(v)) ++counts[v];
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const auto& [view, count] : counts)
    if (count >= min_shared) out.emplace_back(view, count);
  std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) {
    return x.second != y.second ? x.second > y.second : x.first < y.first;
  });
  return out;
}

}  // namespace fpx::geometry
