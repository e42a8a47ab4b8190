image: {width: 64, height: 36}
camera: {attach: cockpit}
aircraft:
  definition:
    name: test
    max_gross_weight: 9000
    pilot_eye: [3, 0.5, -2]
    cockpit:
      bars:
        - {from: [1, -0.5, 0.5], to: [80, -0.5, -0.5]}
    rotors:
      - {radius: 8, blades: 4, rpm: 258, hub: [0, 0, -3]}
  position: [0, 0, 10]
