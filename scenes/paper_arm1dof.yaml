# The 1-DOF robot arm of Rungger, Ding, Stursberg (2009), Sec. 2.4: a carriage of
# mass m_a pushed by a force u grabs a ball of mass m_b at p0 and releases it at p1.
# The ball's position x_B is a state variable, so "the ball ends at p1" is a task.
name: paper_arm1dof
description: >
  Grab the ball at p0 = 0.3 m, carry it to p1 = 0.8 m, release it there and come to
  rest: z1 xdd = u/m_a (free arm), z2 xdd = u/(m_a + m_b) (arm with ball).

parameters: {m_a: 1.0, m_b: 0.5, p0: 0.3, p1: 0.8}

# reach_tolerance: how close a subgoal must be met in that coordinate (the learner's
# default is 0.002 in every coordinate, too tight for a velocity under a force input).
variables:
  - {name: x, unit: m, reach_tolerance: 0.005}     # arm position
  - {name: v, unit: m/s, reach_tolerance: 0.05}    # arm velocity
  - {name: x_B, unit: m, reach_tolerance: 0.005}   # ball position

inputs:
  - {name: u, unit: N, max: 1}   # force on the arm

invariant: {x: [0, 1], v: [-1, 1], x_B: [0, 1]}

locations:
  - name: z1
    description: free arm movement
    flow: {x: v, v: {u: 1/m_a}}
  - name: z2
    description: arm movement with the ball
    flow: {x: v, v: {u: 1/(m_a + m_b)}, x_B: v}
    constraints: [{terms: {x: 1, x_B: -1}, equals: 0, tolerance: 0.01}]

transitions:
  - from: z1          # g12 = {x = p0}: grab the ball (which lies at p0)
    to: z2
    guard:
      - {variable: x, equals: p0, tolerance: 0.01}
      - {terms: {x: 1, x_B: -1}, equals: 0, tolerance: 0.01}
    reset: {actions: [{attach: ball}]}
  - from: z2          # g21 = {x = p1}: release the ball
    to: z1
    guard: [{variable: x, equals: p1, tolerance: 0.01}]
    reset: {actions: [{detach: ball}]}

task:
  initial: {location: z1, state: {x: 0, v: 0, x_B: p0}}
  final:
    location: z1
    state: {x: p1, v: 0, x_B: p1}
    tolerance: {x: 0.02, v: 0.05, x_B: 0.02}

learning:
  initial_reward: -0.1
  time_step: 1/120   # s: two fixed physics steps of 1/240 s per control step

# A carriage of mass m_a on a frictionless rail, pushed by the force u along x; the
# ball (m_b) lies at p0. Carried, the ball's mass makes xdd = u/(m_a + m_b) come out
# of the physics.
world:
  gravity: [0, 0, -9.81]
  time_step: 1/240
  table: {size: [1.6, 0.6, 0.05], top: 0}
  bodies:
    - {name: rail, shape: box, size: [1.1, 0.04, 0.02], mass: 0, position: [0.5, -0.08, 0.01], colour: [0.3, 0.3, 0.35]}
    - {name: carriage, shape: box, size: [0.06, 0.06, 0.06], mass: m_a, position: [0, 0, 0.06], colour: [0.9, 0.75, 0.1]}
    - {name: ball, shape: sphere, size: [0.03], mass: m_b, position: [p0, 0, 0.03], colour: [0.85, 0.1, 0.1]}
  joints:
    - name: slide
      type: prismatic
      parent: rail
      child: carriage
      axis: [1, 0, 0]
      limits: [0, 1]
      motor: {mode: force, input: u}
  gripper: carriage
  observe:
    x: {joint: slide, quantity: position}
    v: {joint: slide, quantity: velocity}
    x_B: {body: ball, quantity: x}
  camera: {eye: [0.5, -1.3, 0.8], target: [0.5, 0.0, 0.0], fov: 45}
