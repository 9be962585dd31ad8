# Bad scenario for tests/test_scenario.cpp: an integer with a fraction
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - stairs: {direction: up, steps: 10.5, rise: 0.16, run: 0.29}
