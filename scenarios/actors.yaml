# A flat 18 m straight past parked cars; a car crosses ahead (back and forth every 6 s) and pedestrians
# pass the robot about 1 m to its side, one towards it and one overtaking it.
name: actors
seed: 6
duration: 25
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 18}
surroundings:
  - parked_car: {s: 4, offset: 3.0}
  - parked_car: {s: 9.5, offset: 3.2, yaw: 180}
  - parked_car: {s: 7, offset: -3.5, yaw: 90}
  - parked_car: {s: 14, offset: -4.5, type: bus}
actors:
  # Crossing ahead of the robot at s = 16, 5 m/s, ping-pong forever from t = 2 s.
  - {type: car, path: [{s: 16, offset: -15}, {s: 16, offset: 15}], speed: 5.0, start: 2.0, repeat: -1}
  # Walking towards the robot 1 m to its left.
  - {type: pedestrian, path: [{s: 18, offset: 1.0}, {s: 0, offset: 1.0}], speed: 1.3, start: 0.0}
  # Overtaking the robot 1.1 m to its right.
  - {type: pedestrian, path: [{s: 0, offset: -1.1}, {s: 18, offset: -1.1}], speed: 1.4, start: 3.0}
