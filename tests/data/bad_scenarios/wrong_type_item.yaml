# Bad scenario for tests/test_scenario.cpp: a segment that is not a one-key map
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight
