# Narrow (paper Table I): walking trails inside a university. Start in front of a building, pass through
# two passages between partitions only one person wide (0.82 m between the panels' centre lines,
# 0.74 m clear), then walk round a wide open space (benches and bins 3-4.5 m away, lamp posts, trees
# and a kiosk 5-9 m away: sparse radar scans) and return to the start. Flat. A rectangle of four left
# turns (radius 3 m): sides A and C are 36 m, B and D 22.33 m.
# Targets (Table I): 134.86 m, no elevation change, 151.39 s, 0.891 m/s; narrow.
# Measured (coral sim, seed 13): walked 135.8 m in 153.7 s (0.891 m/s), elevation range 0.01 m, ends
# 0.04 m from its start, shank contact in 0 of 153650 steps, did not fall.
name: Narrow
seed: 13
duration: 175
speed: 0.895
route:
  width: 2.0
  segments:
    # Side A, heading east (s 0-36): the building front, passage 1 (s 4-14), passage 2 (s 18-26).
    - straight: {length: 4}
    - straight: {length: 10}
    - straight: {length: 4}
    - straight: {length: 8}
    - straight: {length: 10}
    - turn: {angle: 90, radius: 3}
    # Side B, heading north (s 40.7-63.0): the wide space.
    - straight: {length: 22.33}
    - turn: {angle: 90, radius: 3}
    # Side C, heading west (s 67.8-103.8): the wide space.
    - straight: {length: 36}
    - turn: {angle: 90, radius: 3}
    # Side D, heading south (s 108.5-130.8): back along the trees to the building.
    - straight: {length: 22.33}
    - turn: {angle: 90, radius: 3}
surroundings:
  # The building the walk starts in front of (right) and a hedge-like low wall (left).
  - wall: {from: 0.2, to: 3.8, offset: -3.0, height: 8.0, thickness: 0.3}
  - wall: {from: 26.5, to: 35.5, offset: -3.0, height: 8.0, thickness: 0.3}
  # The two passages: 2 m partition panels, 1.4 m high, end to end either side of the path.
  - partition: {s: 5, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 5, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 7, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 7, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 9, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 9, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 11, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 11, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 13, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 13, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 19, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 19, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 21, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 21, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 23, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 23, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 25, offset: 0.41, length: 2.0, height: 1.4, thickness: 0.08}
  - partition: {s: 25, offset: -0.41, length: 2.0, height: 1.4, thickness: 0.08}
  # Partitions standing about between the passages, as on a campus walkway.
  - partition: {s: 16, offset: 1.6, length: 2.0, height: 1.4, thickness: 0.08, yaw: 30}
  - partition: {s: 16, offset: -1.8, length: 2.0, height: 1.4, thickness: 0.08, yaw: -30}
  # The wide space: lamp posts, a few trees and a kiosk, 5-9 m away.
  - pillar: {s: 43.7, offset: 5.5, radius: 0.1, height: 4}
  - pillar: {s: 52.7, offset: 5.5, radius: 0.1, height: 4}
  - pillar: {s: 61.7, offset: 5.5, radius: 0.1, height: 4}
  - tree: {s: 46.7, offset: -7, radius: 0.2, height: 6, crown: 1.5}
  - tree: {s: 54.7, offset: -7, radius: 0.25, height: 7, crown: 1.8}
  - tree: {s: 62.7, offset: -7, radius: 0.2, height: 6, crown: 1.5}
  - pillar: {s: 71.8, offset: -6, radius: 0.1, height: 4}
  - pillar: {s: 81.8, offset: -6, radius: 0.1, height: 4}
  - pillar: {s: 91.8, offset: -6, radius: 0.1, height: 4}
  - pillar: {s: 101.8, offset: -6, radius: 0.1, height: 4}
  - pillar: {s: 85.8, offset: 7.0, radius: 1.5, height: 3.0}
  - tree: {s: 74.8, offset: -8.5, radius: 0.2, height: 6, crown: 1.5}
  - tree: {s: 83.8, offset: -8.5, radius: 0.25, height: 7, crown: 1.8}
  - tree: {s: 92.8, offset: -8.5, radius: 0.2, height: 6, crown: 1.5}
  - tree: {s: 101.8, offset: -8.5, radius: 0.25, height: 7, crown: 1.8}
  # Benches and bins along the paths across the wide space, 3-4.5 m away, so that the radar always has
  # a few static targets.
  - partition: {s: 38, offset: -3.5, length: 1.8, height: 0.5, thickness: 0.4}
  - pillar: {s: 44, offset: -3.0, radius: 0.3, height: 0.9}
  - partition: {s: 52, offset: 3.5, length: 1.8, height: 0.5, thickness: 0.4}
  - pillar: {s: 60, offset: -4.0, radius: 0.3, height: 0.9}
  - partition: {s: 66, offset: -3.5, length: 1.8, height: 0.5, thickness: 0.4, yaw: 45}
  - pillar: {s: 72, offset: 4.5, radius: 0.3, height: 0.9}
  - partition: {s: 78, offset: -3.5, length: 1.8, height: 0.5, thickness: 0.4}
  - pillar: {s: 84, offset: 3.0, radius: 0.3, height: 0.9}
  - partition: {s: 90, offset: 3.5, length: 1.8, height: 0.5, thickness: 0.4}
  - pillar: {s: 96, offset: -3.0, radius: 0.3, height: 0.9}
  - partition: {s: 102, offset: -3.5, length: 1.8, height: 0.5, thickness: 0.4}
  # Side D: a row of trees along the path back.
  - tree: {s: 110.5, offset: -2.5, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 114.5, offset: -2.7, radius: 0.2, height: 6, crown: 1.4}
  - tree: {s: 118.5, offset: -2.5, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 122.5, offset: -2.7, radius: 0.2, height: 6, crown: 1.4}
  - tree: {s: 126.5, offset: -2.5, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 130.5, offset: -2.7, radius: 0.2, height: 6, crown: 1.4}
  - pillar: {s: 113.5, offset: 2, radius: 0.1, height: 4}
  - pillar: {s: 123.5, offset: 2, radius: 0.1, height: 4}
