# Bad scenario for tests/test_scenario.cpp: trail grade beyond -45 degrees
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - trail: {length: 4, roughness: 0.03, grade: -46}
