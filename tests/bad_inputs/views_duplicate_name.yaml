image: {width: 64, height: 36}
aircraft:
  preset: UH-60M
  position: [0, 0, 10]
views:
  - {name: chase, attach: chase}
  - {name: chase, attach: observer, position: [30, 0, 2]}
