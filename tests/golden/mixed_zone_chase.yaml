# The mixed landing zone (assets/terrain/mixed_landing_zone.obj) from the
# chase camera: a UH-60M descending near the east edge of the pavement pad,
# 4 s in. The pad is darker than the fine-dust field around it; the dust
# rises from the field beyond the pad's edge (its colour is the field's),
# the pad beneath the aircraft stays clear. A short wake and few clusters
# keep it quick.
image: {width: 320, height: 180}
frames: {count: 121, fps: 30}
camera:
  attach: chase
  distance: 40 m
  height: 14 m
  vertical_fov_deg: 55
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../../assets/terrain/mixed_landing_zone.obj
aircraft:
  preset: UH-60M
  weight: "22000 lb"
trajectory:
  keyframes:
    - {t: 0, position: [26, -4, 7], heading_deg: 90}
    - {t: 4, position: [26, 0, 3], heading_deg: 90}
wake: {age_revolutions: 4}   # lengthened to reach the ground, then 4 more (docs/scene-format.md, wake)
ground_cover:
  by_material: {pad: desert_pavement, field: fine_dust, sand: desert_sand}
simulation:
  cluster_budget: 3000
