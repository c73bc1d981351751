#pragma once
// A one-line progress bar on stderr, redrawn in place:
//   "coverage [#####...................................]  12% 1234/9876 <note>"

#include <cstdio>
#include <string>

namespace fpx::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label) : label_(std::move(label)) {}

  void operator()(std::size_t done, std::size_t total, const std::string& note = {}) {
    const int percent = total ? static_cast<int>(100 * done / total) : 100;
    if (percent == last_ && done != total && note.empty()) return;
    last_ = percent;
    char bar[41];
    const int filled = percent * 40 / 100;
    for (int i = 0; i < 40; ++i) bar[i] = i < filled ? '#' : '.';
    bar[40] = '\0';
    std::fprintf(stderr, "\r%s [%s] %3d%% %zu/%zu %s", label_.c_str(), bar, percent, done, total,
                 note.c_str());
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::string label_;
  int last_ = -1;
};

}  // namespace fpx::cli
