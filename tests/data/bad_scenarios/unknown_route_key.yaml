# Bad scenario for tests/test_scenario.cpp: unknown key in route
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  closed: true
  segments:
    - straight: {length: 5}
