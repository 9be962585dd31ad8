# Bad scenario for tests/test_scenario.cpp: a number that is not a number
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - stairs: {direction: up, steps: 10, rise: abc, run: 0.29}
