image: {width: 64, height: 36}
camera:
  position: [.nan, -50, 10]
  look_at: [0, 0, 0]
  vertical_fov_deg: 50
terrain:
  mesh: ../data/quad.obj
dust:
  clusters: ../data/two_clusters.csv
