#pragma once
// The JSON of floor-plan localization figures, shared by fpx explore's
// summary.json and fpx localize's localization.json.

#include <nlohmann/json.hpp>

#include "fpx/evaluation/planar_error.hpp"
#include "fpx/explorer/floorplan_reference.hpp"

namespace fpx::cli {

inline nlohmann::ordered_json planar_error_json(const evaluation::PlanarError& e) {
  return {{"translation",
           {{"rmse_m", e.translation.rmse},
            {"mean_m", e.translation.mean},
            {"median_m", e.translation.median},
            {"max_m", e.translation.max}}},
          {"yaw",
           {{"rmse_deg", e.yaw_deg.rmse},
            {"mean_deg", e.yaw_deg.mean},
            {"median_deg", e.yaw_deg.median},
            {"max_deg", e.yaw_deg.max}}}};
}

inline nlohmann::ordered_json localization_updates_json(
    const explorer::FloorPlanReferenceStats& st) {
  nlohmann::ordered_json updates{{"attempts", st.attempts}};
  for (std::size_t k = 0; k < st.by_status.size(); ++k)
    updates[floorplan::to_string(static_cast<floorplan::LocalizationStatus>(k))] = st.by_status[k];
  updates["recoveries"] = st.recoveries;
  return updates;
}

}  // namespace fpx::cli
