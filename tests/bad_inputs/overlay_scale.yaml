image: {width: 64, height: 36}
camera: {attach: cockpit}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
overlay: {scale: 9}
