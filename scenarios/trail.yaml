# A 15 m rough trail (height noise of 4 cm peak on a 0.8 m lattice, 3-degree climb) between flat bits,
# with trees alongside. About 21 m.
name: trail
seed: 4
duration: 35
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 3}
    - trail: {length: 15, roughness: 0.04, grade: 3, wavelength: 0.8}
    - straight: {length: 3}
surroundings:
  - tree: {s: 2.0, offset: 2.2, radius: 0.15, height: 5.0, crown: 1.2}
  - tree: {s: 5.5, offset: -2.5, radius: 0.2, height: 6.0, crown: 1.5}
  - tree: {s: 8.0, offset: 2.8, radius: 0.12, height: 4.0, crown: 1.0}
  - tree: {s: 11.0, offset: -2.2, radius: 0.18, height: 5.0, crown: 1.2}
  - tree: {s: 13.5, offset: 2.4, radius: 0.15, height: 5.5, crown: 1.3}
  - tree: {s: 16.0, offset: -2.8, radius: 0.2, height: 6.0}
  - tree: {s: 19.0, offset: 2.3, radius: 0.15, height: 4.5, crown: 1.0}
