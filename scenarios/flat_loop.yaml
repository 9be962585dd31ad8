# Flat rectangular loop (5 m x 3 m straights, four 90-degree left turns of radius 1.5 m) that returns to
# its start, with walls and pillars around it for the radar to see. About 25 m, 30 s at 0.85 m/s.
name: flat_loop
seed: 1
duration: 40
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 3}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 5}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 3}
    - turn: {angle: 90, radius: 1.5}
surroundings:
  # Outside the loop (the turns go left, so outside is to the right: negative offsets).
  - wall: {from: 0.5, to: 5.0, offset: -2.2, height: 2.0}
  - wall: {from: 13.5, to: 17.5, offset: -2.5, height: 2.5, thickness: 0.2}
  - partition: {s: 9.5, offset: -2.4, length: 2.0, height: 1.2}
  - pillar: {s: 3.0, offset: 2.2, radius: 0.25, height: 3.0}
  - pillar: {s: 15.5, offset: 2.4, radius: 0.3, height: 3.0}
  - pillar: {s: 21.0, offset: -2.3, radius: 0.25, height: 2.5}
  - tree: {s: 11.0, offset: 2.6, radius: 0.15, height: 4.0, crown: 1.0}
