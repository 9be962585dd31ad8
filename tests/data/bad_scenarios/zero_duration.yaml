# Bad scenario for tests/test_scenario.cpp: zero duration
name: bad
seed: 1
duration: 0
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
