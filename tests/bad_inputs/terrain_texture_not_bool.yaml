image: {width: 64, height: 36}
camera: {position: [0, 0, 10], look_at: [0, 20, 0]}
terrain:
  mesh: ../data/quad.obj
  texture: sometimes
