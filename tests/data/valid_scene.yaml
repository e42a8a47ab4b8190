# A small valid scene for command-line tests.
image: {width: 64, height: 36}
frames: {count: 3, fps: 30}
camera:
  position: [0, -50, 10]
  look_at: [0, 0, 3]
  vertical_fov_deg: 40
terrain:
  mesh: quad.obj
dust:
  clusters: two_clusters.csv
