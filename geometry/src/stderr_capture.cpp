#include "fpx/geometry/stderr_capture.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace fpx::geometry {

StderrCapture::StderrCapture() {
  std::fflush(stderr);
  std::cerr.flush();
  char name[] = "/tmp/fpx-stderr-XXXXXX";
  capture_fd_ = ::mkstemp(name);
  if (capture_fd_ < 0) return;  // cannot capture: leave stderr as it is
  ::unlink(name);
  saved_fd_ = ::dup(STDERR_FILENO);
  if (saved_fd_ < 0 || ::dup2(capture_fd_, STDERR_FILENO) < 0) {
    ::close(capture_fd_);
    capture_fd_ = -1;
  }
}

StderrCapture::~StderrCapture() {
  std::fflush(stderr);
  std::cerr.flush();
  if (saved_fd_ >= 0) {
    ::dup2(saved_fd_, STDERR_FILENO);
    ::close(saved_fd_);
  }
  if (capture_fd_ >= 0) ::close(capture_fd_);
}

std::string StderrCapture::text() const {
  std::fflush(stderr);
  std::cerr.flush();
  std::string out;
  if (capture_fd_ < 0) return out;
  char buffer[4096];
  for (off_t offset = 0;;) {
    const ssize_t n = ::pread(capture_fd_, buffer, sizeof buffer, offset);
    if (n <= 0) break;
    out.append(buffer, std::size_t(n));
    offset += n;
    if (out.size() > 65536) break;  // enough to explain a failure
  }
  return out;
}

}  // namespace fpx::geometry
