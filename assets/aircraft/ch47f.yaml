# CH-47F Chinook, tandem rotors.
# Sources (docs/sources.md): 60 ft rotor span (30 ft radius, each rotor) and
# 225 rpm from Army/industry fact sheets and public simulator data; 50,000 lb
# maximum gross weight (Block II: 54,000 lb). Unverified: 3 blades per rotor,
# the 39 ft 2 in hub spacing, hub heights (forward about 12 ft, aft about
# 18 ft) and the rotation senses (forward counter-clockwise, aft clockwise
# seen from above). Chord 0.81 m (32 in), a public figure: unverified.
name: CH-47F
max_gross_weight: "50000 lb"
pilot_eye: [ "22 ft", "2 ft", "-8 ft" ]   # body frame from the wheels' contact point (midway between the hubs); right seat under the forward rotor, 3.5 ft behind the nose; unverified
airframe:
  # Fuselage 51 ft long, 12 ft 5 in wide over the side pods (public CH-47
  # fact sheets; unverified); no tail boom (tandem rotors). Height and
  # floor are estimates. A box-like hull with rounded corners and ends, and
  # the aft pylon under the raised aft hub (shape estimated: unverified).
  cabin_length: "51 ft"
  cabin_width: "12.4 ft"
  cabin_height: "9 ft"
  cabin_x: "0 ft"
  cabin_floor: "1.5 ft"
  tail_length: 0
  cabin_squareness: 5
  cabin_bluntness: 6
  pylons: true
  color: [0.13, 0.15, 0.10]
cockpit:
  # The frame the right-seat pilot sees: the windshield's centre post (on
  # the centreline, 2 ft to the pilot's left), the outboard post, the
  # windshield's top bow and the glare shield's edge (the chin windows below
  # it stay open). Body frame (x forward, y right, z down) from the pilot's
  # eye. Unverified: estimates, not taken from drawings.
  color: [0.03, 0.03, 0.03]
  bars:
    - {from: ["3.3 ft", "-2 ft", "1.8 ft"], to: ["2.4 ft", "-2 ft", "-1.5 ft"], width: "0.25 ft"}
    - {from: ["3 ft", "2 ft", "1.8 ft"], to: ["1.9 ft", "1.8 ft", "-1.5 ft"], width: "0.3 ft"}
    - {from: ["2.4 ft", "-2 ft", "-1.5 ft"], to: ["1.9 ft", "1.8 ft", "-1.5 ft"], width: "0.25 ft"}
    - {from: ["3.3 ft", "-2 ft", "1.8 ft"], to: ["3 ft", "2 ft", "1.8 ft"], width: "0.25 ft"}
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
