# Bad scenario for tests/test_scenario.cpp: a key given twice
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5, length: 6}
