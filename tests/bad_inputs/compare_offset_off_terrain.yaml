terrain:
  mesh: ../data/two_materials.obj
compare:
  - {preset: UH-60M}
  - {preset: UH-60M, offset: [500, 0, 0]}
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 20]}
    - {t: 5, position: [0, 0, 10]}
ground_cover:
  by_material: {pad: desert_pavement, field: fine_dust}
