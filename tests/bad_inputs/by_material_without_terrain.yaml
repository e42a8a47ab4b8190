aircraft:
  preset: UH-60M
  position: [0, 0, 20]
ground_cover:
  by_material: {pad: desert_pavement, default: fine_dust}
