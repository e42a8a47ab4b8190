# The default demo: a UH-60M at 22,000 lb flying an approach to landing on
# the pad of the default terrain over fine dust, seen from the cockpit
# (right seat, 100 deg across), with the briefing overlay. The rotor's
# outwash lifts a cloud that closes over the pad as the aircraft slows
# into the hover: brownout.
image:
  width: 1280
  height: 720
frames:
  count: 660        # 22 s at 30 fps: the approach, the hover, touchdown
  fps: 30
camera:
  attach: cockpit
  pitch_deg: -12    # looking down over the nose at the pad
  # vertical_fov_deg left out: 100 deg across, the cockpit default
sun:
  azimuth_deg: 140
  elevation_deg: 35
terrain:
  mesh: ../assets/terrain/landing_zone.ply
aircraft:
  preset: UH-60M
  weight: "22000 lb"
trajectory:
  manoeuvres:
    # 25 kt at 60 ft on an 8 deg glide slope, one steady deceleration to a
    # 8 ft hover over the pad's centre, a breath, and down at 0.8 m/s.
    - manoeuvre: approach
      touchdown: [0, 0, 0]
      course_deg: 0
      glide_slope_deg: 8
      initial_speed: 25 kt
      initial_height: 60 ft
      flare_height: 8 ft
      hover_time: 0.5
      descent_rate: 0.8
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 20000
  landing_point: [0, 0, 0]
overlay: {}
