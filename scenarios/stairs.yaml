# Flat 3 m, ten steps up (rise 0.16 m, run 0.29 m), a 2 m landing, ten steps down, flat 3 m, with walls
# beside both flights. About 14 m.
name: stairs
seed: 3
duration: 30
speed: 0.85
route:
  width: 1.5
  segments:
    - straight: {length: 3}
    - stairs: {direction: up, steps: 10, rise: 0.16, run: 0.29}
    - straight: {length: 2}
    - stairs: {direction: down, steps: 10, rise: 0.16, run: 0.29}
    - straight: {length: 3}
surroundings:
  - wall: {from: 2.5, to: 11.3, offset: 1.0, height: 1.2}
  - wall: {from: 2.5, to: 11.3, offset: -1.0, height: 1.2}
  - pillar: {s: 1.5, offset: 1.8, radius: 0.2, height: 2.5}
  - pillar: {s: 13.0, offset: -1.8, radius: 0.2, height: 2.5}
