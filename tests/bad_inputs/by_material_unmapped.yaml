aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: ../data/two_materials.obj
ground_cover:
  by_material: {pad: desert_pavement}
