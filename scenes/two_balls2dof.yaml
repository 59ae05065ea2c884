# Two balls on the 2-DOF arm of scenes/paper_arm2dof.yaml (the paper's Sec. 5 robot):
# x = (l, phi, l_A, phi_A, l_B, phi_B), the end effector and the balls A and B in polar
# coordinates. The arm holds one ball at a time; z1/z4 move free as in the paper, z2/z3
# move with A and z5/z6 with B. A ball may be released only where the other one is not:
# "away" (|l_A - l_B| >= 0.1 or |phi_A - phi_B| >= 0.1) is not convex, so each release
# is four parallel transitions, one half-space each (SGA states s34_1 ... s34_4). The
# free switch z1 -> z4 is listed twice (s14_1, s14_2): a simple SGA route uses it once
# per ball.
name: two_balls2dof
description: >
  Move ball A from (1.1, 0.5) to (0.8, pi/3) and ball B from (0.7, -1) to (0.9, -2), one
  at a time, and return the arm to angle 0 without a ball.

variables:
  - {name: l, unit: m}        # end effector: distance from the base axis
  - {name: phi, unit: rad}    # end effector: base angle
  - {name: l_A, unit: m}      # ball A: distance from the base axis
  - {name: phi_A, unit: rad}  # ball A: angle
  - {name: l_B, unit: m}      # ball B
  - {name: phi_B, unit: rad}

inputs:
  - {name: u1, unit: m/s, max: 1}    # linear speed
  - {name: u2, unit: rad/s, max: 1}  # angular speed

invariant: {l: [0.5, 1.2], phi: [-pi, pi], l_A: [0.5, 1.2], phi_A: [-pi, pi], l_B: [0.5, 1.2], phi_B: [-pi, pi]}

locations:
  - name: z1
    description: linear motion without ball
    flow: {l: u1}
  - name: z2
    description: linear motion with ball A
    flow: {l: u1, l_A: u1}
    constraints: &holding_a        # ball A is in the gripper
      - {terms: {l: 1, l_A: -1}, equals: 0, tolerance: 0.01}
      - {terms: {phi: 1, phi_A: -1}, equals: 0, tolerance: 0.01}
  - name: z3
    description: rotational motion with ball A
    flow: {phi: u2, phi_A: u2}
    constraints: *holding_a
  - name: z4
    description: rotational motion without ball
    flow: {phi: u2}
  - name: z5
    description: linear motion with ball B
    flow: {l: u1, l_B: u1}
    constraints: &holding_b        # ball B is in the gripper
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.01}
  - name: z6
    description: rotational motion with ball B
    flow: {phi: u2, phi_B: u2}
    constraints: *holding_b

# Ball A's transitions are the paper's (14, 23, 32, 34, 41, 43) without the grab and
# release on the arm's start axis (12, 21): the family never puts a ball there, and
# with them (and B's 15, 51) the simple SGA routes number over 30000 up to 11 states,
# beyond the route check's 2000; without them, 1124 in all. Ball B's mirror A's
# through z5/z6 (46, 56, 65, 64).
transitions:
  - from: z1          # start rotating, anywhere (towards the first ball)
    to: z4
  - from: z1          # the same switch again, towards the second ball: an SGA route visits
    to: z4            # each state once, and the arm re-adjusts l in z1 between the balls.
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]  # z1 is always there (entered at phi = 0)
  - from: z2          # start rotating with A, anywhere
    to: z3
  - from: z3          # back to linear motion, only at phi = 0, still holding A (the attach
    to: z2            # is idempotent; it tells the world that z2 holds A)
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]
    reset: {actions: [{attach: ball_a}]}
  - from: z3          # release A while rotating, away from B (piece 1 of 4)
    to: z4
    guard: [{terms: {l_A: 1, l_B: -1}, lo: 0.1}]
    reset: {actions: [{detach: ball_a}]}
  - from: z3          # release A while rotating, away from B (piece 2 of 4)
    to: z4
    guard: [{terms: {l_A: 1, l_B: -1}, hi: -0.1}]
    reset: {actions: [{detach: ball_a}]}
  - from: z3          # release A while rotating, away from B (piece 3 of 4)
    to: z4
    guard: [{terms: {phi_A: 1, phi_B: -1}, lo: 0.1}]
    reset: {actions: [{detach: ball_a}]}
  - from: z3          # release A while rotating, away from B (piece 4 of 4)
    to: z4
    guard: [{terms: {phi_A: 1, phi_B: -1}, hi: -0.1}]
    reset: {actions: [{detach: ball_a}]}
  - from: z4          # back to linear motion, only at phi = 0
    to: z1
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]
  - from: z4          # grab A while rotating
    to: z3
    guard: *holding_a
    reset: {actions: [{attach: ball_a}]}
  - from: z5          # start rotating with B, anywhere
    to: z6
  - from: z6          # back to linear motion, only at phi = 0, still holding B
    to: z5
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]
    reset: {actions: [{attach: ball_b}]}
  - from: z6          # release B while rotating, away from A (piece 1 of 4)
    to: z4
    guard: [{terms: {l_B: 1, l_A: -1}, lo: 0.1}]
    reset: {actions: [{detach: ball_b}]}
  - from: z6          # release B while rotating, away from A (piece 2 of 4)
    to: z4
    guard: [{terms: {l_B: 1, l_A: -1}, hi: -0.1}]
    reset: {actions: [{detach: ball_b}]}
  - from: z6          # release B while rotating, away from A (piece 3 of 4)
    to: z4
    guard: [{terms: {phi_B: 1, phi_A: -1}, lo: 0.1}]
    reset: {actions: [{detach: ball_b}]}
  - from: z6          # release B while rotating, away from A (piece 4 of 4)
    to: z4
    guard: [{terms: {phi_B: 1, phi_A: -1}, hi: -0.1}]
    reset: {actions: [{detach: ball_b}]}
  - from: z4          # grab B while rotating
    to: z6
    guard: *holding_b
    reset: {actions: [{attach: ball_b}]}

# The arm ends without a ball at angle 0, at whatever radius it let go of the last one.
task:
  initial: {location: z1, state: {l: 0.5, phi: 0, l_A: 1.1, phi_A: 0.5, l_B: 0.7, phi_B: -1}}
  final:
    location: z4
    state: {l: 0.85, phi: 0, l_A: 0.8, phi_A: pi/3, l_B: 0.9, phi_B: -2}
    tolerance: {l: 0.35, phi: 0.02, l_A: 0.01, phi_A: 0.02, l_B: 0.01, phi_B: 0.02}

learning:
  initial_reward: -0.1   # as the paper scene
  time_step: 1/120

# The paper arm's world with a second ball. Balls collide with the table only (not
# with each other or the arm), so "occupied" is the model's release guard alone.
world:
  gravity: [0, 0, -9.81]
  time_step: 1/240
  table: {size: [3, 3, 0.05], top: 0, colour: [0.55, 0.45, 0.35]}
  bodies:
    - {name: base, shape: cylinder, size: [0.08, 0.12], mass: 0, position: [0, 0, 0.06], colour: [0.3, 0.3, 0.35]}
    - {name: turntable, shape: box, size: [1.3, 0.06, 0.04], mass: 1, position: [0.6, 0, 0.14], colour: [0.2, 0.4, 0.8]}
    - {name: gripper, shape: box, size: [0.05, 0.07, 0.1], mass: 0.3, position: [0, 0, 0.07], colour: [0.95, 0.8, 0.1]}
    - {name: ball_a, shape: sphere, size: [0.035], mass: 0.1, position: [0.965341, 0.527368, 0.035], colour: [0.85, 0.1, 0.1]}
    - {name: ball_b, shape: sphere, size: [0.035], mass: 0.1, position: [0.378212, -0.58903, 0.035], colour: [0.1, 0.65, 0.2]}
  joints:
    - name: base_yaw
      type: revolute
      parent: base
      child: turntable
      anchor: [0, 0, 0]
      axis: [0, 0, 1]
      limits: [-pi, pi]
      motor: {mode: velocity, input: u2, max_force: 500}
    - name: reach
      type: prismatic
      parent: turntable
      child: gripper
      axis: [1, 0, 0]
      limits: [0.5, 1.2]
      motor: {mode: velocity, input: u1, max_force: 500}
  gripper: gripper
  observe:
    l: {joint: reach, quantity: position}
    phi: {joint: base_yaw, quantity: position}
    l_A: {body: ball_a, quantity: radius}
    phi_A: {body: ball_a, quantity: azimuth}
    l_B: {body: ball_b, quantity: radius}
    phi_B: {body: ball_b, quantity: azimuth}
  camera: {eye: [0.0, -2.2, 2.2], target: [0.0, 0.0, 0.0], fov: 55}
