aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: control_material.obj
ground_cover:
  by_material: {pad: desert_pavement}
