# Golden: terrain_only at one sample a pixel (image.samples: 1), the
# surfaces not anti-aliased.
image: {width: 320, height: 180, samples: 1}
camera:
  position: [-150, -300, 40]
  look_at: [0, 0, 0]
  vertical_fov_deg: 50
sun: {azimuth_deg: 135, elevation_deg: 25}
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
