# Stress: radar dropout. Ten steps up (0.16 m rise), a landing, a 12-degree slope down, flat; the radar
# delivers empty scans for 6 s (t 5-11 s) while the robot climbs the stairs, so odometry has only the
# legs and the IMU where the height changes fastest.
# Measured (coral sim, seed 22): walked 24.1 m in 30.2 s, elevation range 1.61 m, shank contact in
# 0 steps, did not fall. Radar: 121 empty scans, all in the window.
name: dropout
seed: 22
duration: 35
speed: 0.85
route:
  width: 1.8
  segments:
    - straight: {length: 3}
    - stairs: {direction: up, steps: 10, rise: 0.16, run: 0.29}
    - straight: {length: 4}
    - ramp: {length: 7.5279, grade: -12}
    - straight: {length: 6}
surroundings:
  - wall: {from: 2.5, to: 6.2, offset: 1.2, height: 1.2}
  - wall: {from: 2.5, to: 6.2, offset: -1.2, height: 1.2}
  - pillar: {s: 1.5, offset: 1.8, radius: 0.2, height: 2.5}
  - pillar: {s: 8.0, offset: -2.0, radius: 0.25, height: 3.0}
  - tree: {s: 12.0, offset: 2.4, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 16.0, offset: -2.5, radius: 0.2, height: 6.0, crown: 1.4}
  - wall: {from: 18.0, to: 23.0, offset: 2.0, height: 2.0}
  - partition: {s: 21.0, offset: -2.2, length: 2.5, height: 1.5}
faults:
  - radar_dropout: {start: 5, end: 11}
