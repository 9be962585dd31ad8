# A ~250 m loop (about 300 s at 0.85 m/s) that returns to its start at its start height: a rectangle of
# four left turns (radius 2 m) whose sides climb and descend by stairs, ramps and rough trail. Every rise
# on one side is undone by its mirror on the opposite side (sides A and C are 60.3 m, B and D 58.5 m),
# so the loop closes exactly. Heights: A climbs to 5.09 m, B peaks at 6.40 m after the trail and ends at
# 4.79 m, C ends at -0.30 m, D returns to 0.
name: mixed_loop
seed: 7
duration: 330
speed: 0.85
route:
  width: 1.8
  segments:
    # Side A, heading east (s = 0 .. 60.3): 2 flights of stairs and a ramp up.
    - straight: {length: 6}
    - stairs: {direction: up, steps: 10, rise: 0.16, run: 0.29, speed: 0.7}
    - straight: {length: 6}
    - ramp: {length: 10, grade: 12}
    - straight: {length: 23}
    - stairs: {direction: up, steps: 8, rise: 0.17, run: 0.30, speed: 0.7}
    - straight: {length: 10}
    - turn: {angle: 90, radius: 2.0}
    # Side B, heading north: a rough trail climbing, a steep ramp down.
    - straight: {length: 10}
    - trail: {length: 25, roughness: 0.04, grade: 3, wavelength: 0.8}
    - straight: {length: 10}
    - ramp: {length: 6, grade: -15}
    - straight: {length: 7.5}
    - turn: {angle: 90, radius: 2.0}
    # Side C, heading west: the mirror of side A, going down.
    - straight: {length: 8}
    - stairs: {direction: down, steps: 10, rise: 0.16, run: 0.29, speed: 0.7}
    - straight: {length: 8}
    - ramp: {length: 10, grade: -12}
    - straight: {length: 21}
    - stairs: {direction: down, steps: 8, rise: 0.17, run: 0.30, speed: 0.7}
    - straight: {length: 8}
    - turn: {angle: 90, radius: 2.0}
    # Side D, heading south: the mirror of side B, back to the start.
    - straight: {length: 8.5}
    - ramp: {length: 6, grade: 15}
    - straight: {length: 11}
    - trail: {length: 25, roughness: 0.04, grade: -3, wavelength: 0.8}
    - straight: {length: 8}
    - turn: {angle: 90, radius: 2.0}
surroundings:
  # Walls beside the stairs of side A and C, a covered stretch (ceiling) on side A, trees along the trails.
  - wall: {from: 5.5, to: 9.5, offset: 1.3, height: 1.2}
  - wall: {from: 5.5, to: 9.5, offset: -1.3, height: 1.2}
  - wall: {from: 47.4, to: 50.8, offset: 1.3, height: 1.2}
  - wall: {from: 47.4, to: 50.8, offset: -1.3, height: 1.2}
  - wall: {from: 132.6, to: 136.5, offset: 1.3, height: 1.2}
  - wall: {from: 132.6, to: 136.5, offset: -1.3, height: 1.2}
  - wall: {from: 174.5, to: 177.9, offset: 1.3, height: 1.2}
  - wall: {from: 174.5, to: 177.9, offset: -1.3, height: 1.2}
  - ceiling: {from: 30, to: 42, height: 3.0}
  - pillar: {s: 32, offset: 1.8, radius: 0.25, height: 3.0}
  - pillar: {s: 36, offset: -1.8, radius: 0.25, height: 3.0}
  - pillar: {s: 40, offset: 1.8, radius: 0.25, height: 3.0}
  - tree: {s: 67, offset: 2.5, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 73, offset: -2.6, radius: 0.2, height: 6.0, crown: 1.4}
  - tree: {s: 80, offset: 2.4, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 88, offset: -2.5, radius: 0.18, height: 5.5, crown: 1.3}
  - parked_car: {s: 3, offset: -3.5}
  - partition: {s: 130, offset: -2.2, length: 3.0, height: 1.5}
  - wall: {from: 138, to: 150, offset: 1.6, height: 2.5}
  - parked_car: {s: 190, offset: 3.5, yaw: 180}
  - parked_car: {s: 243, offset: -3.2, type: bus}
  - tree: {s: 215, offset: 2.5, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 222, offset: -2.4, radius: 0.2, height: 6.0, crown: 1.4}
  - tree: {s: 230, offset: 2.6, radius: 0.15, height: 5.0, crown: 1.2}
actors:
  - {type: pedestrian, path: [{s: 40, offset: 1.0}, {s: 20, offset: 1.0}], speed: 1.2, start: 5.0}
  - {type: car, path: [{s: 110, offset: -15}, {s: 110, offset: 15}], speed: 6.0, start: 100.0, repeat: 3}
