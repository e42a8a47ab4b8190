aircraft:
  preset: UH-60M
  position: [0, 0, 20]
ground_cover:
  preset: fine_dust
  region: {centre: [0, 0, 0], radius: -5}
