# Bad scenario for tests/test_scenario.cpp: zero stair run
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - stairs: {direction: down, steps: 10, rise: 0.16, run: 0}
