# The default demo: a brownout cloud around the landing pad of the default
# terrain, seen from the cockpit of a helicopter on short final.
image:
  width: 1280
  height: 720
frames:
  count: 1
  fps: 30
camera:
  position: [0, -70, 14]
  look_at: [0, 0, 2]
  vertical_fov_deg: 55
lighting: lit
sun:
  azimuth_deg: 140
  elevation_deg: 35
terrain:
  mesh: ../assets/terrain/landing_zone.ply
dust:
  clusters: data/demo_cloud.csv
  color: [0.55, 0.45, 0.33]
