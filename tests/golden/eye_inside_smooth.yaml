# Golden: eye_inside.yaml with the dust smooth (dust.detail off): the
# Gaussians alone, what the exactness tests compare the fast pass on.
image: {width: 320, height: 180}
camera:
  position: [14, 0, 3]
  heading_deg: 60
  pitch_deg: -5
  vertical_fov_deg: 60
sun: {azimuth_deg: 140, elevation_deg: 35}
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
dust:
  clusters: ../../scenes/data/demo_cloud.csv
  color: [0.55, 0.45, 0.33]
  detail: off
