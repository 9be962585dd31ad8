# Bad scenario for tests/test_scenario.cpp: unknown segment type
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - stair: {direction: up, steps: 3, rise: 0.1, run: 0.3}
