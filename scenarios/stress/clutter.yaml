# Stress: radar clutter. Ten steps up, a landing, eight steps down, a gentle slope down and flat; three
# bursts of false alarms and near clutter (15 times the usual rate: rain, spray, a metal fence's
# multipath) on the stairs up, the stairs down and the slope.
# Measured (coral sim, seed 23): walked 22.7 m in 28.4 s, elevation range 1.61 m, shank contact in
# 0 steps, did not fall. Radar: clutter and false alarms make 52-66 % of the points in the bursts (scans
# hit the 100-point cap) against 19 % outside them.
name: clutter
seed: 23
duration: 35
speed: 0.85
route:
  width: 1.8
  segments:
    - straight: {length: 3}
    - stairs: {direction: up, steps: 10, rise: 0.16, run: 0.29}
    - straight: {length: 2}
    - stairs: {direction: down, steps: 8, rise: 0.16, run: 0.29}
    - straight: {length: 2}
    - ramp: {length: 3.6576, grade: -5}
    - straight: {length: 6}
surroundings:
  - wall: {from: 2.5, to: 10.6, offset: 1.2, height: 1.2}
  - wall: {from: 2.5, to: 10.6, offset: -1.2, height: 1.2}
  - pillar: {s: 1.5, offset: 1.8, radius: 0.2, height: 2.5}
  - pillar: {s: 13.0, offset: -1.9, radius: 0.2, height: 2.5}
  - tree: {s: 16.0, offset: 2.4, radius: 0.15, height: 5.0, crown: 1.2}
  - wall: {from: 16.5, to: 21.5, offset: -2.0, height: 2.0}
faults:
  - radar_clutter: {start: 4, end: 7, rate: 15}
  - radar_clutter: {start: 11, end: 14, rate: 15}
  - radar_clutter: {start: 16, end: 19, rate: 15}
