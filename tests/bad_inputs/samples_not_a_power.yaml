image: {width: 64, height: 36, samples: 3}
camera:
  position: [0, -50, 10]
  look_at: [0, 0, 0]
