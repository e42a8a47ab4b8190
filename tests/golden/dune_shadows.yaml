# Golden: the default terrain, no dust; lit, the sun 8 degrees up in the
# west-south-west, behind the dunes' crests (the wind that built them blew
# from there): their lee faces (up to about 20 degrees) cast their shadows
# on the land behind them (render/terrain_sun_shadow.h).
image: {width: 320, height: 180}
camera:
  position: [-150, -300, 40]
  look_at: [0, 0, 0]
  vertical_fov_deg: 50
sun: {azimuth_deg: 250, elevation_deg: 8}
terrain:
  mesh: ../../assets/terrain/landing_zone.ply
