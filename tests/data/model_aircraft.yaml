# The aircraft drawn from a model file (a red box) instead of its outline.
image: {width: 96, height: 54}
camera: {attach: observer, position: [25, 10, 2]}
terrain:
  mesh: quad.obj
aircraft:
  preset: UH-60M
  model: box_aircraft.obj
  position: [0, 0, 6]
