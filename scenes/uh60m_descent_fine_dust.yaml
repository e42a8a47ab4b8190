# A UH-60M at 22,000 lb descending vertically from 30 m onto the landing pad
# over fine dust (silt), then sitting 5 s on the ground with the rotor
# turning: the classic brownout. Seen by an observer 90 m south.
image: {width: 640, height: 360}
frames: {count: 750, fps: 30}      # 25 s
camera:
  position: [0, -90, 6]
  look_at: [0, 0, 6]
  vertical_fov_deg: 45
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../assets/terrain/landing_zone.ply
aircraft:
  preset: UH-60M
  weight: "22000 lb"
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 30]}
    - {t: 20, position: [0, 0, 0]}
    - {t: 25, position: [0, 0, 0]}
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 20000
  landing_point: [0, 0, 0]
