# The 2-DOF robot arm of Rungger, Ding, Stursberg (2009), Sec. 5, read as
# docs/design.md says: x = (l, phi, l_B, phi_B), the end effector and the ball in polar
# coordinates; z3 rotates *with* the ball, z4 without (the printed flows are swapped).
name: paper_arm2dof
description: >
  Move the ball from (l_B, phi_B) = (1.1, 0) to (0.8, pi/3) with a prismatic joint
  (l) on a revolute base (phi), moving linearly or rotationally, never both at once.

variables:
  - {name: l, unit: m}        # end effector: distance from the base axis
  - {name: phi, unit: rad}    # end effector: base angle
  - {name: l_B, unit: m}      # ball: distance from the base axis
  - {name: phi_B, unit: rad}  # ball: angle

inputs:
  - {name: u1, unit: m/s, max: 1}    # linear speed
  - {name: u2, unit: rad/s, max: 1}  # angular speed

# inv(z) = [0.5, 1.2] x [-pi, pi] x [0.5, 1.2] x [-pi, pi] for every location.
invariant: {l: [0.5, 1.2], phi: [-pi, pi], l_B: [0.5, 1.2], phi_B: [-pi, pi]}

locations:
  - name: z1
    description: linear motion without ball
    flow: {l: u1}
  - name: z2
    description: linear motion with ball
    flow: {l: u1, l_B: u1}
    constraints: &holding        # the ball is in the gripper
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.01}
  - name: z3
    description: rotational motion with ball
    flow: {phi: u2, phi_B: u2}
    constraints: *holding
  - name: z4
    description: rotational motion without ball
    flow: {phi: u2}

# Listed in the order of the SGA states s12, s14, s21, s23, s32, s34, s41, s43.
transitions:
  - from: z1          # grab: the gripper at the ball, in both coordinates
    to: z2
    guard: *holding
    reset: {actions: [{attach: ball}]}
  - from: z1          # start rotating, anywhere
    to: z4
  - from: z2          # release, anywhere
    to: z1
    reset: {actions: [{detach: ball}]}
  - from: z2          # start rotating with the ball, anywhere
    to: z3
  - from: z3          # back to linear motion, only at phi = 0
    to: z2
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]
  - from: z3          # release while rotating, anywhere
    to: z4
    reset: {actions: [{detach: ball}]}
  - from: z4          # back to linear motion, only at phi = 0
    to: z1
    guard: [{variable: phi, equals: 0, tolerance: 0.01}]
  - from: z4          # grab while rotating
    to: z3
    guard: *holding
    reset: {actions: [{attach: ball}]}

task:
  initial: {location: z1, state: {l: 0.5, phi: 0, l_B: 1.1, phi_B: 0}}
  final:
    location: z4
    state: {l: 0.8, phi: 0, l_B: 0.8, phi_B: pi/3}
    tolerance: {l: 0.01, phi: 0.02, l_B: 0.01, phi_B: 0.02}

learning:
  initial_reward: -0.1   # Sec. 5: SGA rewards start at -0.1
  time_step: 1/120       # s: two fixed physics steps of 1/240 s per control step

# The arm in physics: a revolute base joint (phi) carries a prismatic joint (l) along
# the turntable's x axis, so the gripper moves in polar coordinates (l, phi); both are
# velocity-controlled by u2 and u1. The ball lies on the table at (l_B, phi_B).
world:
  gravity: [0, 0, -9.81]
  time_step: 1/240
  table: {size: [3, 3, 0.05], top: 0, colour: [0.55, 0.45, 0.35]}
  bodies:
    - {name: base, shape: cylinder, size: [0.08, 0.12], mass: 0, position: [0, 0, 0.06], colour: [0.3, 0.3, 0.35]}
    - {name: turntable, shape: box, size: [1.3, 0.06, 0.04], mass: 1, position: [0.6, 0, 0.14], colour: [0.2, 0.4, 0.8]}
    - {name: gripper, shape: box, size: [0.05, 0.07, 0.1], mass: 0.3, position: [0, 0, 0.07], colour: [0.95, 0.8, 0.1]}
    - {name: ball, shape: sphere, size: [0.035], mass: 0.1, position: [1.1, 0, 0.035], colour: [0.85, 0.1, 0.1]}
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
    l_B: {body: ball, quantity: radius}
    phi_B: {body: ball, quantity: azimuth}
  camera: {eye: [0.75, -1.25, 1.15], target: [0.5, 0.35, 0.0], fov: 55}
