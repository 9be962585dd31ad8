# Bad scenario for tests/test_scenario.cpp: negative stair rise
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
    - stairs: {direction: up, steps: 10, rise: -0.16, run: 0.29}
