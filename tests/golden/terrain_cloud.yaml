# Golden: a ring cloud over the landing pad, seen from short final.
image: {width: 320, height: 180}
camera:
  position: [0, -70, 14]
  look_at: [0, 0, 2]
  vertical_fov_deg: 55
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
dust:
  clusters: ../../scenes/data/demo_cloud.csv
  color: [0.55, 0.45, 0.33]
