#pragma once
// Private to the DXF reader: the file as a list of (group code, value) pairs.

#include <string>
#include <string_view>
#include <vector>

namespace fpx::floorplan::dxf {

struct Group {
  int code = 0;
  std::string value;  ///< trimmed of surrounding white space
  int line = 0;       ///< 1-based line of the group code in the file
};

/// Splits ASCII DXF text into groups. Throws std::runtime_error naming the line
/// when a group code is not an integer or the last code has no value line.
std::vector<Group> tokenize(std::string_view text);

/// The group's value as a finite double; throws std::runtime_error naming the
/// line when it is not a number or is NaN/Inf.
double to_double(const Group& group);
/// The group's value as an integer; throws std::runtime_error otherwise.
long to_int(const Group& group);

}  // namespace fpx::floorplan::dxf
