# Bad scenario for tests/test_scenario.cpp: two patches overlapping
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
    - {from: 1, to: 3, friction: 0.2}
    - {from: 2, to: 4, soft: true}
