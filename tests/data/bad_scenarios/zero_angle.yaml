# Bad scenario for tests/test_scenario.cpp: zero turn angle
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - turn: {angle: 0, radius: 1.5}
