# Garage (paper Table I): a garage, a narrow corridor and the outside of the building. Start inside the
# garage (ceiling 2.8 m, pillars, parked cars), walk down a corridor 0.8 m wide (walls 0.45 m either
# side of the path, a ceiling 2.4 m up), out along the building's outer wall, past a service road and
# back in through the garage door to the start. Flat. A rectangle of four left turns (radius 2.5 m):
# sides A and C are 36 m, B and D 25.8 m.
# Targets (Table I): 138.52 m, no elevation change, 161.68 s, 0.857 m/s; narrow, indoor and outdoor.
# Close passes (the paper's radar-drift case): cars driving the garage aisle 2.2 m beside the robot
# (towards it at the start, from behind it at the end), cars on the service road 3 m to the right,
# pedestrians 1.2-1.4 m beside the robot in the garage and outside.
# Measured (coral sim, seed 15): walked 139.6 m in 164.1 s (0.857 m/s), elevation range 0.01 m, ends
# 0.04 m from its start, shank contact in 0 of 164117 steps, did not fall. Close passes the radar saw
# (actor points nearer than 4 m, episodes): 23 (cars 18, pedestrians 5).
name: Garage
seed: 15
duration: 185
speed: 0.86
route:
  width: 2.0
  segments:
    # Side A, heading east (s 0-36): the garage (s 0-20), the corridor (s 20-34).
    - straight: {length: 20}
    - straight: {length: 14}
    - straight: {length: 2}
    - turn: {angle: 90, radius: 2.5}
    # Side B, heading north (s 39.9-65.7): along the building's outer wall.
    - straight: {length: 25.8}
    - turn: {angle: 90, radius: 2.5}
    # Side C, heading west (s 69.7-105.7): the outer wall on the left, the service road on the right.
    - straight: {length: 36}
    - turn: {angle: 90, radius: 2.5}
    # Side D, heading south (s 109.6-135.4): in through the garage door (s 117.6) to the start.
    - straight: {length: 25.8}
    - turn: {angle: 90, radius: 2.5}
surroundings:
  # The garage: ceiling, pillars 3 m either side, cars parked in bays behind them, the back walls.
  - ceiling: {from: 0, to: 20, height: 2.8, width: 12}
  - ceiling: {from: 117.58, to: 135.38, height: 2.8, width: 12}
  - ceiling: {from: 135.38, to: 139.30, height: 2.8, width: 4.8}
  - pillar: {s: 2, offset: 3, radius: 0.25, height: 3}
  - pillar: {s: 2, offset: -3, radius: 0.25, height: 3}
  - pillar: {s: 10, offset: 3, radius: 0.25, height: 3}
  - pillar: {s: 10, offset: -3, radius: 0.25, height: 3}
  - pillar: {s: 18, offset: 3, radius: 0.25, height: 3}
  - pillar: {s: 18, offset: -3, radius: 0.25, height: 3}
  - pillar: {s: 119.6, offset: 3, radius: 0.25, height: 3}
  - pillar: {s: 119.6, offset: -3, radius: 0.25, height: 3}
  - pillar: {s: 127.6, offset: 3, radius: 0.25, height: 3}
  - pillar: {s: 127.6, offset: -3, radius: 0.25, height: 3}
  - parked_car: {s: 1.5, offset: -5, yaw: 90}
  - parked_car: {s: 4.5, offset: -5, yaw: 270}
  - parked_car: {s: 7.5, offset: -5, yaw: 90}
  - parked_car: {s: 13.5, offset: -5, yaw: 90}
  - parked_car: {s: 16.5, offset: -5, yaw: 270}
  - parked_car: {s: 2.5, offset: 5, yaw: 90}
  - parked_car: {s: 5.5, offset: 5, yaw: 270}
  - parked_car: {s: 11.5, offset: 5, yaw: 270}
  - parked_car: {s: 14.5, offset: 5, yaw: 90}
  - parked_car: {s: 17.5, offset: 5, yaw: 270}
  - parked_car: {s: 119.1, offset: -5, yaw: 90}
  - parked_car: {s: 125.1, offset: -5, yaw: 90}
  - parked_car: {s: 128.1, offset: -5, yaw: 270}
  - parked_car: {s: 131.1, offset: -5, yaw: 90}
  - parked_car: {s: 134.1, offset: -5, yaw: 270}
  - wall: {from: 0.2, to: 19.5, offset: -7.5, height: 2.8, thickness: 0.3}
  - wall: {from: 117.58, to: 135.18, offset: -7.5, height: 2.8, thickness: 0.3}
  # The corridor: walls 0.45 m either side of the path, a low ceiling.
  - wall: {from: 20, to: 34, offset: 0.45, height: 2.4, thickness: 0.1}
  - wall: {from: 20, to: 34, offset: -0.45, height: 2.4, thickness: 0.1}
  - ceiling: {from: 20, to: 34, height: 2.4, thickness: 0.15, width: 1.2}
  # Outside: the building's outer wall on the left, trees and lamp posts on the right, the garage door.
  - wall: {from: 40.43, to: 65.23, offset: 1.6, height: 7.0, thickness: 0.3}
  - wall: {from: 70.15, to: 105.15, offset: 1.6, height: 7.0, thickness: 0.3}
  - tree: {s: 42.9, offset: -2.6, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 48.9, offset: -3.4, radius: 0.2, height: 6, crown: 1.4}
  - tree: {s: 54.9, offset: -2.6, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 60.9, offset: -3.4, radius: 0.2, height: 6, crown: 1.4}
  - pillar: {s: 73.7, offset: -1.7, radius: 0.1, height: 4}
  - pillar: {s: 81.7, offset: -1.7, radius: 0.1, height: 4}
  - pillar: {s: 89.7, offset: -1.7, radius: 0.1, height: 4}
  - pillar: {s: 97.7, offset: -1.7, radius: 0.1, height: 4}
  - tree: {s: 75.7, offset: -6, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 83.7, offset: -6, radius: 0.2, height: 6, crown: 1.4}
  - tree: {s: 91.7, offset: -6, radius: 0.15, height: 5, crown: 1.2}
  - tree: {s: 99.7, offset: -6, radius: 0.2, height: 6, crown: 1.4}
  - pillar: {s: 117.58, offset: 1.6, radius: 0.3, height: 2.8}
  - pillar: {s: 117.58, offset: -1.6, radius: 0.3, height: 2.8}
  - wall: {from: 109.88, to: 117.28, offset: 2.5, height: 6.0, thickness: 0.3}
actors:
  # Cars driving the garage aisle 2.2 m to the robot's right: towards it at the start, from behind at the end.
  - {type: car, path: [{s: 19.5, offset: -2.2}, {s: 0.5, offset: -2.2}], speed: 3.0, repeat: -1, loop: true}
  - {type: car, path: [{s: 118.58, offset: -2.2}, {s: 134.88, offset: -2.2}], speed: 3.0, start: 140, repeat: -1, loop: true}
  # The service road along side C, 3 m and 5.5 m to the right, both ways.
  - {type: car, path: [{s: 105.65, offset: -3.0}, {s: 69.65, offset: -3.0}], speed: 6.0, repeat: -1, loop: true}
  - {type: car, path: [{s: 69.65, offset: -5.5}, {s: 105.65, offset: -5.5}], speed: 7.0, start: 2, repeat: -1, loop: true}
  # Pedestrians to and fro beside the robot: in the garage at the start and at the end, along the wall.
  - {type: pedestrian, path: [{s: 1, offset: 1.3}, {s: 19, offset: 1.3}], speed: 1.2, repeat: -1}
  - {type: pedestrian, path: [{s: 64.73, offset: -1.3}, {s: 40.93, offset: -1.3}], speed: 1.3, repeat: -1}
  - {type: pedestrian, path: [{s: 134.38, offset: 1.4}, {s: 118.58, offset: 1.4}], speed: 1.1, repeat: -1}
