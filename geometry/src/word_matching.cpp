#include "fpx/geometry/word_matching.hpp"

#include <algorithm>

namespace fpx::geometry {

namespace {

// (word, index) sorted by word, words that occur more than once left out.
std::vector<std::pair<std::uint32_t, std::size_t>> unique_sorted(
    std::span<const std::uint32_t> words) {
  std::vector<std::pair<std::uint32_t, std::size_t>> all;
  all.reserve(words.size());
  for (std::size_t i = 0; i < words.size(); ++i) all.emplace_back(words[i], i);
  std::sort(all.begin(), all.end());
  std::vector<std::pair<std::uint32_t, std::size_t>> out;
  out.reserve(all.size());
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i + 1;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    if (j == i + 1) out.push_back(all[i]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> match_unique_words(
    std::span<const std::uint32_t> a, std::span<const std::uint32_t> b) {
  const auto ua = unique_sorted(a), ub = unique_sorted(b);
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::size_t i = 0, j = 0;
  while (i < ua.size() && j < ub.size()) {
    if (ua[i].first < ub[j].first) {
      ++i;
    } else if (ub[j].first < ua[i].first) {
      ++j;
    } else {
      pairs.emplace_back(ua[i++].second, ub[j++].second);
    }
  }
  return pairs;
}

std::vector<std::uint32_t> WordIndex::distinct(std::span<const std::uint32_t> words) const {
  std::vector<std::uint32_t> w(words.begin(), words.end());
  std::sort(w.begin(), w.end());
  w.erase(std::unique(w.begin(), w.end()), w.end());
  return w;
}

void WordIndex::add(std::uint32_t view, std::span<const std::uint32_t> words) {
  for (const std::uint32_t w : distinct(words)) views_of_word_[w].push_back(view);
}

}  // namespace fpx::geometry
