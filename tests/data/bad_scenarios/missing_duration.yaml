# Bad scenario for tests/test_scenario.cpp: no duration
name: bad
seed: 1
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
