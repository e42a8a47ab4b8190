# A hover over the 20 m quad with ground objects dense enough to be seen on
# it (tests/capi: a host draws them as `brownout render` does).
image: {width: 96, height: 54}
camera:
  position: [0, -30, 6]
  look_at: [0, 0, 2]
  vertical_fov_deg: 50
terrain:
  mesh: quad.obj
  objects: {clear_radius: 2 m, radius: 14 m, per_hectare: 2000}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
ground_cover:
  preset: fine_dust
