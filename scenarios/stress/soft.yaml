# Stress: soft ground. Flat 3 m, then a soft patch (mud, grass: MuJoCo's soft contact, solref 0.05 1)
# over 4 m of flat ground, a 5 m slope up at 8 degrees, the 3 m top and the first metre of the slope
# down; then dry ground to the end. The feet sink in and the stance legs are no longer rigid, which
# biases leg odometry.
# Measured (feet.csv, stance feet = normal force > 20 N, flat stretches): the foot centres stand 16 mm
# lower on the soft patch than on dry ground (0.022 m against 0.037 m; foot radius 0.04 m).
# Measured (coral sim, seed 25): walked 24.2 m in 30.9 s, elevation range 0.71 m, shank contact in
# 0 steps, did not fall.
name: soft
seed: 25
duration: 35
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 3}
    - straight: {length: 4}
    - ramp: {length: 5, grade: 8}
    - straight: {length: 3}
    - ramp: {length: 5, grade: -8}
    - straight: {length: 4}
ground:
  patches:
    - {from: 3, to: 16, soft: true}
surroundings:
  - tree: {s: 2.0, offset: 2.3, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 6.0, offset: -2.5, radius: 0.2, height: 6.0, crown: 1.4}
  - tree: {s: 10.0, offset: 2.6, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 14.0, offset: -2.4, radius: 0.18, height: 5.5, crown: 1.3}
  - pillar: {s: 18.0, offset: 2.0, radius: 0.25, height: 3.0}
  - wall: {from: 17.0, to: 23.5, offset: -2.0, height: 2.0}
