aircraft:
  definition:
    name: test
    max_gross_weight: 9000
    rotors:
      - radius: "-26 ft"
        blades: 4
        rpm: 258
        hub: [0, 0, -3]
  position: [0, 0, 5]
