# Bell 407 / ARH-70 Arapaho, main rotor only.
# Sources (REFERENCE.md): 35 ft diameter (17.5 ft radius, 962 ft^2 disk), 4
# blades, 5,000 lb internal gross weight from Bell 407 public
# specifications; the ARH-70's 5,250 lb is unverified. Unverified: rotor
# speed about 413 rpm, counter-clockwise rotation, hub height (overall height
# 11 ft 8 in), chord 0.27 m.
name: Bell-407
max_gross_weight: "5250 lb"
pilot_eye: [ "6 ft", "1.5 ft", "-6.5 ft" ]   # body frame from the wheels' contact point; right seat, unverified
rotors:
  - name: main
    radius: "17.5 ft"
    blades: 4
    rpm: 413
    direction: ccw
    hub: [0, 0, "-10.5 ft"]
    chord: 0.27
