# Bad scenario for tests/test_scenario.cpp: ramp grade beyond 45 degrees
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - ramp: {length: 4, grade: 50}
