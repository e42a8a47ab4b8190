aircraft:
  preset: UH-60M
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 20]}
    - {t: 31536000, position: [0, 0, 10]}
ground_cover:
  preset: fine_dust
