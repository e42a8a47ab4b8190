aircraft:
  preset: UH-60M
  weight: 0
  position: [0, 0, 4.37]
