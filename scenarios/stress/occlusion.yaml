# Stress: radar occlusion. A 28 m walk up a 12-degree slope, across a 9 m top and down again; while the
# robot crosses the top (t 13-21 s) a bus (12 x 2.5 x 3 m) drives across its way 3 m ahead of it, filling
# the radar's view for several seconds (the radar_occlusion fault: the bus takes the window to drive 30 m
# across). The slope either side makes height matter to odometry that loses the radar.
# Measured (coral sim, seed 21): walked 28.4 m in 35.6 s, elevation range 1.28 m, shank contact in
# 0 steps, did not fall. Radar: during the window 48 % of the radar points are on the bus, which fills
# more than half of 54 of 119 scans.
name: occlusion
seed: 21
duration: 40
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 4}
    - ramp: {length: 6, grade: 12}
    - straight: {length: 9}
    - ramp: {length: 6, grade: -12}
    - straight: {length: 3}
surroundings:
  - wall: {from: 0.5, to: 9.5, offset: 2.0, height: 2.0}
  - pillar: {s: 2.0, offset: -2.0, radius: 0.25, height: 3.0}
  - pillar: {s: 12.0, offset: 2.2, radius: 0.25, height: 3.0}
  - pillar: {s: 17.0, offset: -2.2, radius: 0.25, height: 3.0}
  - partition: {s: 22.0, offset: 2.2, length: 2.5, height: 1.5}
  - wall: {from: 19.5, to: 27.5, offset: -2.0, height: 2.0}
faults:
  - radar_occlusion: {start: 13, end: 21, distance: 3}
