# Bad scenario for tests/test_scenario.cpp: actor without a path
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
actors:
  - {type: pedestrian, speed: 1.3}
