# Bad scenario for tests/test_scenario.cpp: the route crosses over itself at a different height
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 3}
    - ramp: {length: 5, grade: 15}
    - straight: {length: 2}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 4}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 10}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 4}
    - turn: {angle: 90, radius: 1.5}
    - straight: {length: 6}
