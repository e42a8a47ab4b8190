image: {width: 64, height: 36}
camera:
  position: [0, -50, 10
