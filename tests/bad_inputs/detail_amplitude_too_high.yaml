aircraft:
  preset: UH-60M
  position: [0, 0, 10]
ground_cover:
  preset: fine_dust
  detail_amplitude: 1.5
