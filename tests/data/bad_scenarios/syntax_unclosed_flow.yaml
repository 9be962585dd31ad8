# Bad scenario for tests/test_scenario.cpp: YAML syntax error (unclosed flow map; yaml-cpp notices it on the next line)
name: bad
seed: 1
duration: 10
speed: 0.85
route:
  width: 2.0
  segments:
    - straight: {length: 5
    - straight: {length: 3}
