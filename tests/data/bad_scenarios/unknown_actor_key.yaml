# Bad scenario for tests/test_scenario.cpp: unknown key in an actor
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
actors:
  - type: car
    path: [{s: 1, offset: -5}, {s: 1, offset: 5}]
    sped: 5
