aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: ../data/quad.obj
ground_cover:
  preset: fine_dust
  region: {centre: [500, 0, 0], radius: 30}
