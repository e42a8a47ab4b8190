image: {width: 64, height: 36}
camera:
  position: [0, -50, 10]
  look_at: [0, 0, 0]
  vertical_fov_deg: 50
terrain:
  mesh: ../data/quad.obj
dust:
  clusters: csv_half_origin.csv
