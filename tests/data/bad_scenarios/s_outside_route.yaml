# Bad scenario for tests/test_scenario.cpp: a pillar past the route's end
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - straight: {length: 3}
surroundings:
  - pillar: {s: 9, offset: 1.5, radius: 0.25, height: 3}
