aircraft:
  preset: UH-60M
  position: [0, 0, 20]
ground_cover:
  preset: fine_dust
simulation: {cluster_budget: 1000000000}
