#include "fpx/explorer/planner_validate.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace fpx::explorer {

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

void validate(const ViewGainConfig& c) {
  require(c.yaw_sections >= 1, "yaw_sections must be >= 1");
  require(c.sections_per_view >= 1 && c.sections_per_view <= c.yaw_sections,
          "sections_per_view must lie in [1, yaw_sections]");
  require(c.ray_spacing_rad > 0.0, "ray_spacing_deg must be > 0");
  require(c.max_range_m > 0.0, "gain_range_m must be > 0");
  require(c.vertical_fov_rad > 0.0, "vertical_fov_deg must be > 0");
}

void validate(const PlannerConfig& c) {
  validate(c.gain);
  require(c.extension_range_m > 0.0, "extension_range_m must be > 0");
  require(c.sampling_radius_m > 0.0, "sampling_radius_m must be > 0");
  require(c.expansions_per_s >= 0, "expansions_per_s must be >= 0");
  require(c.max_nodes >= 2, "max_nodes must be >= 2");
  require(c.max_slope_rad > 0.0 && c.max_slope_rad <= std::numbers::pi / 2.0,
          "max_slope_deg must lie in (0, 90]");
  require(c.min_height_m < c.max_height_m, "min_height_m must be below max_height_m");
  require(c.v_max > 0.0, "v_max must be > 0");
  require(c.yaw_rate_max > 0.0, "yaw_rate_max must be > 0");
}

}  // namespace fpx::explorer
