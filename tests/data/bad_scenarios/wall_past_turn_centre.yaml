# Bad scenario for tests/test_scenario.cpp: a wall inside a left turn, beyond its centre
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - turn: {angle: 90, radius: 1.5}
surroundings:
  - wall: {from: 4, to: 7, offset: 1.6, height: 2}
