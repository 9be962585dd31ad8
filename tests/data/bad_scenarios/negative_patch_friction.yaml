# Bad scenario for tests/test_scenario.cpp: negative patch friction
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5}
ground:
  patches:
    - {from: 1, to: 2, friction: -0.1}
