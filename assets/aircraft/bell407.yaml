# Bell 407 / ARH-70 Arapaho, main rotor only.
# Sources (docs/sources.md): 35 ft diameter (17.5 ft radius, 962 ft^2 disk), 4
# blades, 5,000 lb internal gross weight from Bell 407 public
# specifications; the ARH-70's 5,250 lb is unverified. Unverified: rotor
# speed about 413 rpm, counter-clockwise rotation, hub height (overall height
# 11 ft 8 in), chord 0.27 m.
name: Bell-407
max_gross_weight: "5250 lb"
pilot_eye: [ "6 ft", "1.5 ft", "-6.5 ft" ]   # body frame from the wheels' contact point; right seat, unverified
airframe:
  # Bell 407 fuselage about 34 ft with the tail boom, cabin about 5 ft wide
  # (public specifications; unverified split and height).
  cabin_length: "16 ft"
  cabin_width: "5 ft"
  cabin_height: "5.5 ft"
  cabin_x: "1 ft"
  cabin_floor: "1.2 ft"
  tail_length: "18 ft"
  color: [0.55, 0.55, 0.58]
cockpit:
  # The frame the right-seat pilot sees: the windshield's centre post (on
  # the centreline, 1.5 ft to the pilot's left), the outboard post, the
  # top bow and the glare shield's edge (the chin window below it stays
  # open). Body frame (x forward, y right, z down) from the pilot's eye.
  # Unverified: estimates, not taken from drawings.
  color: [0.03, 0.03, 0.03]
  bars:
    - {from: ["2.8 ft", "-1.5 ft", "1.6 ft"], to: ["2 ft", "-1.5 ft", "-1.3 ft"], width: "0.21 ft"}
    - {from: ["2.5 ft", "1.7 ft", "1.6 ft"], to: ["1.5 ft", "1.55 ft", "-1.3 ft"], width: "0.25 ft"}
    - {from: ["2 ft", "-1.5 ft", "-1.3 ft"], to: ["1.5 ft", "1.55 ft", "-1.3 ft"], width: "0.21 ft"}
    - {from: ["2.8 ft", "-1.5 ft", "1.6 ft"], to: ["2.5 ft", "1.7 ft", "1.6 ft"], width: "0.21 ft"}
rotors:
  - name: main
    radius: "17.5 ft"
    blades: 4
    rpm: 413
    direction: ccw
    hub: [0, 0, "-10.5 ft"]
    chord: 0.27
