image: {width: 64, height: 36}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
camera:
  attach: chase
  position: [0, -40, 10]
