# Bad scenario for tests/test_scenario.cpp: zero route width
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 0
  segments:
    - straight: {length: 5}
