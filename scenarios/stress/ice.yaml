# Stress: foot slip on ice. Flat 4 m, a 6 m icy patch, a 5-degree slope up whose upper half is icy too,
# a flat top, the same slope down on dry ground, flat. Both icy patches (icy_ground faults) have friction
# 0.15 and the robot keeps walking; at 0.1 this trot falls on the flat patch within 3 s.
# Measured (feet.csv, stance feet = normal force > 20 N): mean horizontal stance-foot speed 0.18 m/s on
# the flat ice and 0.56 m/s on the icy slope, against 0.05 m/s on dry ground (the sphere's rolling).
# Measured (coral sim, seed 24): walked 30.2 m in 37.9 s, elevation range 0.53 m, shank contact in
# 0 steps, did not fall.
name: ice
seed: 24
duration: 40
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 4}
    - straight: {length: 6}
    - straight: {length: 2}
    - ramp: {length: 6, grade: 5}
    - straight: {length: 3}
    - ramp: {length: 6, grade: -5}
    - straight: {length: 3}
surroundings:
  - pillar: {s: 2.0, offset: 2.0, radius: 0.25, height: 3.0}
  - wall: {from: 4.0, to: 10.0, offset: -2.0, height: 1.5}
  - pillar: {s: 13.0, offset: 2.2, radius: 0.25, height: 3.0}
  - tree: {s: 19.5, offset: -2.4, radius: 0.15, height: 5.0, crown: 1.2}
  - wall: {from: 21.0, to: 29.0, offset: 2.0, height: 2.0}
faults:
  - icy_ground: {from: 4, to: 10, friction: 0.15}
  - icy_ground: {from: 15, to: 18, friction: 0.15}
