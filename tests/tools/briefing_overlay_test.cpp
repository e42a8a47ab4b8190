// The briefing overlay's text: the landing-point transmittance only when
// the landing point is in view.
#include <gtest/gtest.h>

#include "tools/job/briefing_overlay.h"

namespace brownout::tools {
namespace {

TEST(BriefingOverlay, LandingTransmittanceOnlyWhenTheLandingPointIsInView) {
  OverlayValues v;
  v.t = 18.7;
  v.radar_altitude = 8 * 0.3048;
  v.ground_speed = 0;
  v.visibility = 0.0;
  v.landing_transmittance = 0.94;
  const std::vector<std::string> seen = overlay_lines(OverlayOptions{}, v);
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_EQ(seen[0], "T+  18.7 s");
  EXPECT_EQ(seen[1], "RALT    8 ft");
  EXPECT_EQ(seen[3], "GROUND VIS   0%");
  EXPECT_EQ(seen[4], "LZ T 0.94");
  // Below the cockpit, in the clear core, out of the frame: 0.94 would say
  // the pilot sees the pad while the windscreen is brown.
  v.landing_in_view = false;
  EXPECT_EQ(overlay_lines(OverlayOptions{}, v)[4], "LZ OUT OF VIEW");
  // The visibility lines go together.
  OverlayOptions no_visibility;
  no_visibility.visibility = false;
  EXPECT_EQ(overlay_lines(no_visibility, v).size(), 3u);
}

}  // namespace
}  // namespace brownout::tools
