image: {width: 64, height: 36}
frames:
  count: 3
  fps: 30
  shutter_angle: 400
camera:
  position: [0, -50, 10]
  look_at: [0, 0, 0]
