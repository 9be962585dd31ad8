# Bad scenario for tests/test_scenario.cpp: route without segments
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
