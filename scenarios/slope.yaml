# Flat, a 16-degree ramp up, a flat top, the same ramp down, flat. About 18 m, 21 s at 0.85 m/s.
name: slope
seed: 2
duration: 30
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 3}
    - ramp: {length: 5, grade: 16}
    - straight: {length: 2}
    - ramp: {length: 5, grade: -16}
    - straight: {length: 3}
surroundings:
  - pillar: {s: 2.0, offset: 2.0, radius: 0.25, height: 3.0}
  - pillar: {s: 9.0, offset: -2.0, radius: 0.25, height: 2.0}
  - wall: {from: 12.0, to: 18.0, offset: 2.0, height: 2.0}
  - partition: {s: 16.0, offset: -2.2, length: 2.5, height: 1.5}
