# Bad scenario for tests/test_scenario.cpp: a boolean that is not one
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
ground:
  patches:
    - {from: 1, to: 2, soft: maybe}
