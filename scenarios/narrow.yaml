# A straight 8 m passage between walls 0.8 m apart (centres at offset +-0.4, 0.1 m thick: 0.7 m clear),
# with a flat approach and exit. 14 m.
name: narrow
seed: 5
duration: 25
speed: 0.85
route:
  width: 1.5
  segments:
    - straight: {length: 3}
    - straight: {length: 8}
    - straight: {length: 3}
surroundings:
  - wall: {from: 3, to: 11, offset: 0.4, height: 2.0, thickness: 0.1}
  - wall: {from: 3, to: 11, offset: -0.4, height: 2.0, thickness: 0.1}
  - pillar: {s: 1.0, offset: 1.5, radius: 0.2, height: 2.0}
  - pillar: {s: 13.0, offset: -1.5, radius: 0.2, height: 2.0}
