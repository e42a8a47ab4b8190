aircraft:
  preset: UH-60M
  position: [0, 0, 20]
ground_cover:
  preset: fine_dust
  size_bins:
    - {diameter: 1e-5, fraction: 0.5}
    - {diameter: 5e-5, fraction: 0.3}
