# A torque-driven turntable arm on a table tilted by a few degrees (the tilted1dof
# family's base): the arm, a bar of mass m_arm and length L turning about the z axis,
# grabs a block (mass m_b) lying under its tip at angle p0, carries it to p1, releases
# it there and comes to rest. x = (phi, w, phi_B): the arm's angle and angular speed,
# and the block's azimuth.
#
# The automaton knows the inertias exactly (z1: w' = u / I_arm, z2: w' = u / (I_arm +
# m_b r^2 + m_b s^2 / 6)) and nothing of gravity: the world's tilt makes a torque
# -(m_arm L/2 + m_b r) g sin(alpha) sin(phi - psi) about the axis (psi the downhill
# direction), so holding the arm anywhere but downhill needs an input the model does
# not predict. With no tilt (this file: alpha = 0) the model is exact.
name: tilted1dof
description: >
  Grab the block at p0 = 0.5 rad, carry it to p1 = -0.6 rad, release it there and
  hold the arm at rest: a torque |u| <= 1 N m turns the arm (w' = u / I).

parameters: {m_arm: 1.0, L: 0.6, width: 0.05, m_b: 0.4, r: 0.55, s: 0.04, p0: 0.5, p1: -0.6}

variables:
  - {name: phi, unit: rad, reach_tolerance: 0.005}   # arm angle
  - {name: w, unit: rad/s, reach_tolerance: 0.05}    # arm angular speed
  - {name: phi_B, unit: rad, reach_tolerance: 0.005} # block azimuth

inputs:
  - {name: u, unit: N m, max: 1}   # torque on the arm

invariant: {phi: [-pi, pi], w: [-2, 2], phi_B: [-pi, pi]}

locations:
  - name: z1
    description: free arm
    flow: {phi: w, w: {u: 1/(m_arm*(L*L + width*width)/12 + m_arm*L*L/4)}}
  - name: z2
    description: arm with the block
    flow: {phi: w, w: {u: 1/(m_arm*(L*L + width*width)/12 + m_arm*L*L/4 + m_b*r*r + m_b*s*s/6)}, phi_B: w}
    constraints: [{terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.02}]

transitions:
  - from: z1          # grab the block (under the arm's tip at p0)
    to: z2
    guard:
      - {variable: phi, equals: p0, tolerance: 0.01}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.01}
    reset: {actions: [{attach: block}]}
  - from: z2          # release it at p1
    to: z1
    guard: [{variable: phi, equals: p1, tolerance: 0.01}]
    reset: {actions: [{detach: block}]}

task:
  initial: {location: z1, state: {phi: 0, w: 0, phi_B: p0}}
  final:
    location: z1
    state: {phi: p1, w: 0, phi_B: p1}
    tolerance: {phi: 0.02, w: 0.05, phi_B: 0.02}

learning:
  initial_reward: -0.1
  time_step: 1/120   # s: two fixed physics steps of 1/240 s per control step

# The bar turns on a static post; the block lies on the table under the bar's tip.
# The family tilts gravity by alpha towards psi (the table's slope; the block's
# friction, 0.8, holds it there).
world:
  gravity: [0, 0, -9.81]
  time_step: 1/240
  table: {size: [1.6, 1.6, 0.05], top: 0}
  bodies:
    - {name: post, shape: cylinder, size: [0.04, 0.12], mass: 0, position: [0, 0, 0.06], colour: [0.3, 0.3, 0.35]}
    - {name: bar, shape: box, size: [L, width, 0.04], mass: m_arm, position: [L/2, 0, 0.1], colour: [0.9, 0.75, 0.1]}
    - {name: block, shape: box, size: [s, s, s], mass: m_b, position: [r*0.8775825619, r*0.4794255386, 0.02], yaw: p0, colour: [0.85, 0.1, 0.1]}
  joints:
    - name: turn
      type: revolute
      parent: post
      child: bar
      anchor: [0, 0, 0.1]
      axis: [0, 0, 1]
      motor: {mode: force, input: u}
  gripper: bar
  observe:
    phi: {joint: turn, quantity: position}
    w: {joint: turn, quantity: velocity}
    phi_B: {body: block, quantity: azimuth}
  camera: {eye: [0.2, -1.6, 1.3], target: [0.0, 0.0, 0.0], fov: 45}
