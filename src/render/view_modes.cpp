#include "render/view_modes.h"

#include "render/view_mode_colors.h"

namespace render {

namespace {

const std::array<ViewModeInfo, kViewModeCount> kViewModes = {{
    {ViewMode::kShaded, "shaded", "shaded", LegendKind::kNone, false, true, shaded_colors},
    {ViewMode::kHeatmap, "heatmap", "heatmap of the selected joint", LegendKind::kWeightRamp, true, false,
     heatmap_colors},
    {ViewMode::kDominant, "dominant", "dominant joint", LegendKind::kJointList, false, false, dominant_colors},
    {ViewMode::kInfluences, "influences", "influence count", LegendKind::kCountSwatches, false, false,
     influence_colors},
    {ViewMode::kWeightSum, "weight-sum", "weight-sum error", LegendKind::kErrorRamp, false, false, weight_sum_colors},
    {ViewMode::kDifference, "difference", "difference to authored", LegendKind::kDistanceRamp, false, false,
     difference_colors},
    {ViewMode::kFourInfluences, "four-influences", "motion lost to 4 influences", LegendKind::kMotionRamp, false, false,
     four_influence_colors},
    {ViewMode::kSkinningGap, "lbs-dqs", "linear blend vs dual quaternion", LegendKind::kGapRamp, false, false,
     skinning_gap_colors},
}};

}  // namespace

const std::array<ViewModeInfo, kViewModeCount>& view_modes() {
  return kViewModes;
}

const ViewModeInfo& view_mode_info(ViewMode mode) {
  const size_t i = static_cast<size_t>(mode);
  return kViewModes[i < kViewModeCount ? i : 0];
}

const char* to_string(ViewMode mode) {
  return view_mode_info(mode).name;
}

bool parse_view_mode(const std::string& name, ViewMode* out) {
  for (const ViewModeInfo& row : kViewModes) {
    if (name == row.name) {
      *out = row.id;
      return true;
    }
  }
  return false;
}

}  // namespace render
