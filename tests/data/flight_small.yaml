# A small physics-driven flight for crash-safety and determinism tests: a
# UH-60M settling from 12 m to a 6 m hover over fine dust, 2 s at 30 fps.
image: {width: 96, height: 54}
frames: {count: 60, fps: 30}
camera:
  position: [0, -60, 6]
  look_at: [0, 0, 4]
  vertical_fov_deg: 50
terrain:
  mesh: quad.obj
aircraft:
  preset: UH-60M
trajectory:
  keyframes:
    - {t: 0, position: [0, 0, 12]}
    - {t: 2, position: [0, 0, 6]}
ground_cover:
  preset: fine_dust
simulation:
  cluster_budget: 4000
