image: {width: 64, height: 36}
camera: {attach: chase}
aircraft:
  preset: UH-60M
  model: a_file.txt
  position: [0, 0, 10]
