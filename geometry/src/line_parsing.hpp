#pragma once
// Shared helpers of the trajectory readers: splitting a line into fields and
// converting them to numbers with "line N: ..." errors.

#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "fpx/geometry/trajectory.hpp"

namespace fpx::geometry::detail {

/// True for a line that is empty, all blanks, or a '#' comment.
bool is_blank_or_comment(std::string_view line);

/// Fields separated by runs of blanks and/or commas (TUM, KITTI).
std::vector<std::string_view> split_blanks(std::string_view line);
/// Comma-separated fields with surrounding blanks trimmed; empty fields kept (CSV).
std::vector<std::string_view> split_commas(std::string_view line);

/// Parses a finite double or throws InputError(file, "line N: ...").
double parse_number(std::string_view field, const std::string& file, std::size_t line_number);
/// True when the whole field parses as a number.
bool is_number(std::string_view field);

/// The quaternion (w, x, y, z), or InputError when its norm is zero or overflows (the
/// pose would not be a rotation after normalizing).
Eigen::Quaterniond quaternion(double w, double x, double y, double z, const std::string& file,
                              std::size_t line_number);

/// Throws unless `stamp` is finite and after the last stamp of `trajectory`.
void check_stamp_order(const Trajectory& trajectory, double stamp, const std::string& file,
                       std::size_t line_number);

/// "line N: " prefix.
std::string at_line(std::size_t line_number);

}  // namespace fpx::geometry::detail
