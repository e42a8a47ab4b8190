# The same UH-60M approach as scenes/mixed_landing_zone.yaml, 65 m east:
# in the fine-dust field, 30 m beyond the pad's edge. The outwash lifts
# the field all round it and the aircraft browns out early.
image: {width: 1280, height: 720}
frames:
  count: 660        # 22 s at 30 fps: the approach, the hover, touchdown
  fps: 30
views:
  - {name: cockpit, attach: cockpit, pitch_deg: -12}
  - {name: chase, attach: chase, distance: 45 m, height: 14 m, vertical_fov_deg: 50}
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../assets/terrain/mixed_landing_zone.obj
aircraft:
  preset: UH-60M
  weight: "22000 lb"
trajectory:
  manoeuvres:
    # The demo's approach: 25 kt at 60 ft on an 8 deg glide slope, one steady
    # deceleration to an 8 ft hover over the touchdown point, down at 0.8 m/s.
    - manoeuvre: approach
      touchdown: [65, 0, 0]
      course_deg: 0
      glide_slope_deg: 8
      initial_speed: 25 kt
      initial_height: 60 ft
      flare_height: 8 ft
      hover_time: 0.5
      descent_rate: 0.8
ground_cover:
  by_material: {pad: desert_pavement, field: fine_dust, sand: desert_sand}
simulation:
  cluster_budget: 20000
  landing_point: [65, 0, 0]
overlay: {}
