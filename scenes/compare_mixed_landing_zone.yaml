# The mixed landing zone side by side: the left UH-60M lands on the
# desert-pavement pad (scenes/mixed_landing_zone.yaml), the right flies the
# identical approach moved 65 m east, into the fine-dust field 30 m beyond
# the pad's edge (scenes/mixed_landing_zone_field.yaml). The strip plots
# each pilot's transmittance to their own touchdown point.
image: {width: 640, height: 360}     # each panel; the frame is 1280 x 520
frames: {count: 660, fps: 30}        # 22 s: the whole approach and touchdown
camera:
  attach: chase
  distance: 45 m
  height: 14 m
  vertical_fov_deg: 50
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../assets/terrain/mixed_landing_zone.obj
compare:
  - {preset: UH-60M, weight: "22000 lb", label: "UH-60M on the pad"}
  - {preset: UH-60M, weight: "22000 lb", label: "UH-60M in the field", offset: [65, 0, 0]}
trajectory:
  manoeuvres:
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
