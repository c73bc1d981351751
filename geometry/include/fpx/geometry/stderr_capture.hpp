#pragma once
// Third-party libraries that print on the process's stderr (OpenCV's imread
// writes its decoder errors to std::cerr, libpng warns with fprintf) must not
// reach the user, whose stderr carries only fpx's own one-line errors. While a
// StderrCapture lives, file descriptor 2 goes to a temporary file; text()
// returns what was written, and the destructor restores the descriptor.
// Not for concurrent use: descriptor 2 is process-wide.

#include <string>

namespace fpx::geometry {

class StderrCapture {
 public:
  StderrCapture();
  ~StderrCapture();
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;

  /// Everything written to stderr since construction.
  std::string text() const;

 private:
  int saved_fd_ = -1;
  int capture_fd_ = -1;
};

}  // namespace fpx::geometry
