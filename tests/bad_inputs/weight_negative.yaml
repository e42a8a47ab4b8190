aircraft:
  preset: UH-60M
  weight: "-5 lb"
  position: [0, 0, 4.37]
