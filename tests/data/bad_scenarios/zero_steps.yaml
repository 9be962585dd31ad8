# Bad scenario for tests/test_scenario.cpp: zero steps
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - stairs: {direction: up, steps: 0, rise: 0.16, run: 0.29}
