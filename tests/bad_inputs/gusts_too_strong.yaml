aircraft:
  preset: UH-60M
  weight: "22000 lb"
  position: [0, 0, 4.37]
wake: {gusts: 0.8}
