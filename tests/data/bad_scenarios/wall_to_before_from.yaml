# Bad scenario for tests/test_scenario.cpp: a wall ending before it starts
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
surroundings:
  - wall: {from: 4, to: 2, offset: 1.2, height: 2}
