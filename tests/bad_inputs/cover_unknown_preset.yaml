aircraft:
  preset: UH-60M
  position: [0, 0, 20]
ground_cover:
  preset: moon_dust
