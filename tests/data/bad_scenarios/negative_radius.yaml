# Bad scenario for tests/test_scenario.cpp: negative turn radius
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - turn: {angle: 90, radius: -1.5}
