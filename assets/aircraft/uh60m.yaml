# UH-60M Black Hawk, main rotor only (the tail rotor's thrust is sideways and
# small; it is not modelled).
# Sources (docs/sources.md): radius 26.83 ft, 4 blades, 258 rpm and 22,000 lb
# maximum gross weight from UH-60 sizing scripts and public data sheets;
# chord 0.527 m (solidity 0.082) from the same.
name: UH-60M
max_gross_weight: "22000 lb"
pilot_eye: [ "13 ft", "2 ft", "-7.5 ft" ]   # body frame from the wheels' contact point; right seat, unverified
airframe:
  # Fuselage 50 ft 0.75 in long and 7 ft 9 in wide (public UH-60 data
  # sheets); the split into a 30 ft cabin and a 20 ft tail boom, the cabin
  # height and position are unverified estimates from three-view drawings.
  cabin_length: "30 ft"
  cabin_width: "7.75 ft"
  cabin_height: "6.5 ft"
  cabin_x: "2 ft"
  cabin_floor: "1.5 ft"
  tail_length: "20 ft"
  color: [0.13, 0.15, 0.10]   # olive drab, linear
cockpit:
  # The frame the right-seat pilot sees: the windshield's centre post (on
  # the centreline, 2 ft to the pilot's left), the outboard post, the
  # windshield's top bow and the glare shield's edge. Body frame (x forward,
  # y right, z down) from the pilot's eye. Unverified: estimates of where
  # these lie, not taken from drawings; a reference for the eye, not a model.
  color: [0.03, 0.03, 0.03]
  bars:
    - {from: ["3.1 ft", "-2 ft", "1.7 ft"], to: ["2.3 ft", "-2 ft", "-1.4 ft"], width: "0.25 ft"}
    - {from: ["2.8 ft", "1.8 ft", "1.7 ft"], to: ["1.8 ft", "1.65 ft", "-1.4 ft"], width: "0.3 ft"}
    - {from: ["2.3 ft", "-2 ft", "-1.4 ft"], to: ["1.8 ft", "1.65 ft", "-1.4 ft"], width: "0.25 ft"}
    - {from: ["3.1 ft", "-2 ft", "1.7 ft"], to: ["2.8 ft", "1.8 ft", "1.7 ft"], width: "0.25 ft"}
rotors:
  - name: main
    radius: "26.83 ft"
    blades: 4
    rpm: 258
    direction: ccw          # seen from above; unverified (docs/sources.md)
    hub: [0, 0, "-12.5 ft"] # body frame (x fwd, y right, z down) from the wheels' contact point; hub height 12-13 ft on the ground, unverified
    shaft_tilt_forward_deg: 3  # unverified: typical of the type
    chord: 0.527
