aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: ../data/two_materials.obj
ground_cover:
  mask:
    image: ../data/cover_mask.png
    colors: {"#808080": desert_pavement, "grey": fine_dust}
