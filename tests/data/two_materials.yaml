# Ground cover from a mesh's two materials: desert pavement west of x = 0,
# fine dust east of it (tests/tools/scene_file_test.cpp).
aircraft:
  preset: UH-60M
  position: [0, 0, 20]
terrain:
  mesh: two_materials.obj
ground_cover:
  by_material:
    pad: desert_pavement
    field: {preset: fine_dust, surface_loading: 2}
