# Two aircraft, one approach: a UH-60M at 22,000 lb and a CH-47F at
# 50,000 lb flown along the identical approach to landing over the same
# fine dust, seen from the same chase camera, side by side. The strip under
# the panels plots each pilot's eye-to-landing-point transmittance.
image: {width: 640, height: 360}     # each panel; the frame is 1280 x 520
frames: {count: 690, fps: 30}        # 23 s: the whole approach and touchdown
camera:
  attach: chase
  distance: 45 m
  height: 12 m
  vertical_fov_deg: 45
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../assets/terrain/landing_zone.ply
compare:
  - {preset: UH-60M, weight: "22000 lb"}
  - {preset: CH-47F, weight: "50000 lb"}
trajectory:
  # A short final: 25 kt at 60 ft on an 8 deg slope, braking at 1 m/s^2 to a 10 ft
  # hover over the pad, then down.
  manoeuvres:
    - manoeuvre: approach
      touchdown: [0, 0, 0]
      course_deg: 0
      glide_slope_deg: 8
      initial_speed: 25 kt
      initial_height: 60 ft
      deceleration: 1.0
      flare_height: 10 ft
      hover_time: 1
      descent_rate: 0.6
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 20000
  landing_point: [0, 0, 0]
