aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: ../data/two_materials.obj
ground_cover:
  mask:
    image: ../data/cover_mask.png
    extent: [[0, 0], [200, 200]]
    colors: {"#808080": desert_pavement, "#c8aa78": fine_dust}
