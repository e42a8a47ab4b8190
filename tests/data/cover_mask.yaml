# Ground cover from a mask image over the terrain: 2 x 2 pixels over the
# 100 m square, desert pavement in the north-west quarter, fine dust in the
# rest (tests/tools/scene_file_test.cpp).
aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: two_materials.obj
ground_cover:
  mask:
    image: cover_mask.png
    colors: {"#808080": desert_pavement, "#c8aa78": fine_dust}
