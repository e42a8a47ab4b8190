# A UH-60M lands on the desert-pavement pad of the mixed landing zone
# (assets/terrain/mixed_landing_zone.obj: a pad of 35 m radius at the
# origin in a field of fine dust, a strip of desert sand west of it). The
# ground cover comes from the mesh's own materials. The approach crosses the
# field, so dust rises behind and beside it; over the pad the outwash finds
# little to lift, and only the fine dust past the pad's edge browns it out,
# late and lightly. scenes/mixed_landing_zone_field.yaml flies the same
# approach 30 m beyond the pad's edge, in the field;
# scenes/compare_mixed_landing_zone.yaml shows both side by side.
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
      touchdown: [0, 0, 0]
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
  landing_point: [0, 0, 0]
overlay: {}
