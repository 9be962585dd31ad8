# Bad scenario for tests/test_scenario.cpp: an actor path point before the start
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
actors:
  - type: pedestrian
    speed: 1.3
    path:
      - {s: 1, offset: 1}
      - {s: -1, offset: 1}
