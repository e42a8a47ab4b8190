# Two seconds of a UH-60M hovering low over the boundary of
# tests/data/two_materials.obj (desert pavement west, fine dust east), for
# the metrics CSV's airborne mass by cover (tests/tools/cli_test.cpp).
frames: {count: 61, fps: 30}
aircraft:
  preset: UH-60M
  position: [0, 0, 3]
wake: {age_revolutions: 4}
terrain:
  mesh: two_materials.obj
ground_cover:
  by_material:
    pad: desert_pavement
    field: {preset: fine_dust, surface_loading: 2}
simulation:
  cluster_budget: 2000
