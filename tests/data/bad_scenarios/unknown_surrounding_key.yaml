# Bad scenario for tests/test_scenario.cpp: unknown key in a pillar
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
surroundings:
  - pillar: {s: 2, offset: 1.5, diameter: 0.5, height: 3}
