image: {width: 64, height: 36}
camera: {attach: chase, own_shadow: false}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
