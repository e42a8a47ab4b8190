aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: ../data/two_materials.obj
ground_cover:
  mask:
    image: mask_unknown_color.png
    colors: {"#808080": desert_pavement, "#c8aa78": fine_dust}
