#include "dxf_tokens.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace fpx::floorplan::dxf {
namespace {

std::string_view trim(std::string_view s) {
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  };
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string where(const Group& g) { return "line " + std::to_string(g.line + 1); }

}  // namespace

std::vector<Group> tokenize(std::string_view text) {
  // Strip a UTF-8 byte-order mark that some editors write.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  std::vector<Group> groups;
  std::size_t pos = 0;
  int line = 0;
  const auto next_line = [&](std::string_view& out) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    out = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    return true;
  };
  std::string_view code_line;
  while (next_line(code_line)) {
    const int code_line_no = line;
    const std::string_view code_text = trim(code_line);
    if (code_text.empty() && pos >= text.size()) break;  // trailing blank line
    int code = 0;
    const auto [ptr, ec] =
        std::from_chars(code_text.data(), code_text.data() + code_text.size(), code);
    if (ec != std::errc() || ptr != code_text.data() + code_text.size() || code_text.empty())
      throw std::runtime_error("line " + std::to_string(code_line_no) +
                               ": group code expected, found '" +
                               std::string(code_text.substr(0, 40)) + "'");
    if (code < -5 || code > 1071)
      throw std::runtime_error("line " + std::to_string(code_line_no) + ": group code " +
                               std::to_string(code) + " out of the DXF range [-5, 1071]");
    std::string_view value_line;
    if (!next_line(value_line))
      throw std::runtime_error("line " + std::to_string(code_line_no) + ": group code " +
                               std::to_string(code) + " has no value line (truncated file?)");
    groups.push_back(Group{code, std::string(trim(value_line)), code_line_no});
    if (code == 0 && groups.back().value == "EOF") break;
  }
  return groups;
}

double to_double(const Group& g) {
  std::string_view v = g.value;
  if (v.size() > 1 && v[0] == '+' && v[1] != '-' && v[1] != '+')
    v.remove_prefix(1);  // from_chars rejects '+'

  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || ptr != v.data() + v.size())
    throw std::runtime_error(where(g) + ": group " + std::to_string(g.code) +
                             ": number expected, found '" + g.value + "'");
  if (!std::isfinite(x))
    throw std::runtime_error(where(g) + ": group " + std::to_string(g.code) +
                             ": non-finite value '" + g.value + "'");
  return x;
}

long to_int(const Group& g) {
  const std::string_view v = g.value;
  long x = 0;
  const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || ptr != v.data() + v.size())
    throw std::runtime_error(where(g) + ": group " + std::to_string(g.code) +
                             ": integer expected, found '" + g.value + "'");
  return x;
}

}  // namespace fpx::floorplan::dxf
