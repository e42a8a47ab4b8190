aircraft:
  preset: UH-60M
ground_cover:
  preset: fine_dust
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 20]}
    - {t: 5, position: [0, 0, -30]}
