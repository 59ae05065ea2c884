name: tiny
variables:
  - {name: x, unit: m}
  - {name: y, unit: m}
inputs:
  - {name: u, unit: m/s, max: 1}
invariant: {x: [0, 1], y: [0, 1]}
locations:
  - name: a
    flow: {x: u}
  - name: b
    flow: {y: w}
transitions:
  - from: a
    to: b
    guard: [{variable: x, equals: 0.5, tolerance: 0.01}]
task:
  initial: {location: a, state: {x: 0, y: 0}}
  final: {location: b, state: {x: 0.5, y: 1}, tolerance: 0.01}
