# Bad scenario for tests/test_scenario.cpp: turn radius below half the width
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - turn: {angle: 90, radius: 0.8}
