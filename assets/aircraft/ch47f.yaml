# CH-47F Chinook, tandem rotors.
# Sources (REFERENCE.md): 60 ft rotor span (30 ft radius, each rotor) and
# 225 rpm from Army/industry fact sheets and public simulator data; 50,000 lb
# maximum gross weight (Block II: 54,000 lb). Unverified: 3 blades per rotor,
# the 39 ft 2 in hub spacing, hub heights (forward about 12 ft, aft about
# 18 ft) and the rotation senses (forward counter-clockwise, aft clockwise
# seen from above). Chord 0.81 m (32 in) is a public figure not in
# REFERENCE.md: unverified.
name: CH-47F
max_gross_weight: "50000 lb"
pilot_eye: [ "43 ft", "2 ft", "-8 ft" ]   # body frame from the wheels' contact point; right seat, unverified
rotors:
  - name: forward
    radius: "30 ft"
    blades: 3
    rpm: 225
    direction: ccw
    hub: ["19.58 ft", 0, "-12 ft"]
    chord: 0.81
    thrust_share: 0.5
  - name: aft
    radius: "30 ft"
    blades: 3
    rpm: 225
    direction: cw
    hub: ["-19.58 ft", 0, "-18 ft"]
    chord: 0.81
    thrust_share: 0.5
