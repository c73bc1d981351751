#include "line_parsing.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

#include "fpx/geometry/input_error.hpp"

namespace fpx::geometry::detail {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

}  // namespace

std::string at_line(std::size_t line_number) {
  return "line " + std::to_string(line_number) + ": ";
}

bool is_blank_or_comment(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

std::vector<std::string_view> split_blanks(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (is_blank(line[i]) || line[i] == ',')) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]) && line[i] != ',') ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        trim(line.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

bool is_number(std::string_view field) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double v = 0.0;
  const auto res = std::from_chars(field.data(), field.data() + field.size(), v);
  return !field.empty() && res.ec == std::errc() && res.ptr == field.data() + field.size();
}

double parse_number(std::string_view field, const std::string& file, std::size_t line_number) {
  std::string_view digits = field;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);  // as Python's float()
  double v = 0.0;
  const auto res = std::from_chars(digits.data(), digits.data() + digits.size(), v);
  if (digits.empty() || res.ec != std::errc() || res.ptr != digits.data() + digits.size())
    throw InputError(file, at_line(line_number) + "'" + std::string(field) + "' is not a number");
  if (!std::isfinite(v))
    throw InputError(file,
                     at_line(line_number) + "'" + std::string(field) + "' is not a finite number");
  return v;
}

Eigen::Quaterniond quaternion(double w, double x, double y, double z, const std::string& file,
                              std::size_t line_number) {
  const Eigen::Quaterniond q(w, x, y, z);
  if (!(q.norm() > 1e-9)) throw InputError(file, at_line(line_number) + "quaternion has zero norm");
  if (!std::isfinite(q.norm()))
    throw InputError(file, at_line(line_number) + "quaternion norm overflows");
  return q;
}

void check_stamp_order(const Trajectory& trajectory, double stamp, const std::string& file,
                       std::size_t line_number) {
  if (!trajectory.empty() && !(stamp > trajectory.stamps.back()))
    throw InputError(file, at_line(line_number) + "timestamp " + shortest(stamp) +
                               " is not after the previous one (" +
                               shortest(trajectory.stamps.back()) + ")");
}

}  // namespace fpx::geometry::detail
