# The base scene of the sweep tests: a UH-60M settling from 8 m to a 3 m
# hover over fine dust, 1.5 s at 30 fps (the cloud starts within it), few
# clusters. No image or camera: a sweep only flies and measures.
frames: {count: 45, fps: 30}
terrain:
  mesh: quad.obj
aircraft:
  preset: UH-60M
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 8]}
    - {t: 1.5, position: [0, 0, 3]}
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 2000
