aircraft:
  preset: MI-26
  weight: "22000 lb"
  position: [0, 0, 4.37]
