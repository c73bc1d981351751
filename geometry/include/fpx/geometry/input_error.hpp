#pragma once
// The one error type for bad user input. The CLI prints it as
//   fpx: error: <file>: <what is wrong>
// and exits with status 2.

#include <stdexcept>
#include <string>

namespace fpx::geometry {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, const std::string& what)
      : std::runtime_error(what), file_(std::move(file)) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace fpx::geometry
