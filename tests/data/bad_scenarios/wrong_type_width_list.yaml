# Bad scenario for tests/test_scenario.cpp: a list where a number is expected
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: [1, 2]
  segments:
    - straight: {length: 5}
