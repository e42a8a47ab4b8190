# A tiny comparison with the overlay for the physics-file round trip: two
# aircraft settling over fine dust, 12 frames of 64x36, few clusters.
image: {width: 64, height: 36}
frames: {count: 12, fps: 30}
camera:
  attach: chase
  distance: 40 m
  height: 10 m
terrain:
  mesh: quad.obj
compare:
  - {preset: UH-60M, weight: "22000 lb"}
  - {preset: CH-47F, weight: "50000 lb"}
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 6]}
    - {t: 0.4, position: [0, 0, 4]}
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 500
overlay: {}
