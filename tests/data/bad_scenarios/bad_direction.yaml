# Bad scenario for tests/test_scenario.cpp: stairs direction neither up nor down
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - stairs: {direction: sideways, steps: 3, rise: 0.16, run: 0.29}
