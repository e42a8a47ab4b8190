image: {width: 64, height: 36}
camera: {attach: chase, cockpit_frame: true}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
