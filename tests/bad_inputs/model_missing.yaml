image: {width: 64, height: 36}
camera: {attach: chase}
aircraft:
  preset: UH-60M
  model: no_such_helicopter.glb
  position: [0, 0, 10]
