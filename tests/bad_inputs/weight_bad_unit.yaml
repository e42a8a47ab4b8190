aircraft:
  preset: UH-60M
  weight: "22000 stone"
  position: [0, 0, 4.37]
