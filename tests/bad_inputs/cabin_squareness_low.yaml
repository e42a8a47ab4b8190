image: {width: 64, height: 36}
camera: {attach: chase}
aircraft:
  definition:
    name: test
    max_gross_weight: 9000
    airframe:
      cabin_squareness: 1
    rotors:
      - {radius: 8, blades: 4, rpm: 258, hub: [0, 0, -3]}
  position: [0, 0, 10]
