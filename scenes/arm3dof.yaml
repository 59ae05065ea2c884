# The 2-DOF arm of paper_arm2dof.yaml with a third, vertical prismatic joint (the lift
# h) and a wall on the table across the arm's axis phi = 0, where all linear motion
# happens. x = (l, phi, h, l_B, phi_B, h_B): the gripper in cylindrical coordinates and
# the ball's centre (h_B its height). One motion at a time, as in the paper.
#
# The wall is modelled convexly: the carried ball may be inside the wall's radius band
# [0.77, 0.93] m only lifted (entered at h >= 0.15, kept at h >= 0.14: the ball's
# bottom above the wall's top at 0.12 m). So every with-ball motion comes in an "in"
# (l <= 0.77) and an "out" (l >= 0.93) version, and one location, lin_high, carries
# the lifted ball at any radius. The free arm passes through the wall (arm bodies touch nothing).
name: arm3dof
description: >
  Move the ball from (l_B, phi_B) = (0.65, 1) inside the wall to (1.05, -1) outside
  it: grab while rotating, rotate back to the axis, lift, carry over the wall, lower,
  rotate, release and return to angle 0.

variables:
  - {name: l, unit: m}        # gripper: distance from the base axis
  - {name: phi, unit: rad}    # gripper: base angle
  - {name: h, unit: m}        # gripper: lift above table height
  - {name: l_B, unit: m}      # ball: distance from the base axis
  - {name: phi_B, unit: rad}  # ball: angle
  - {name: h_B, unit: m}      # ball: height of its centre (0.035 on the table)

inputs:
  - {name: u1, unit: m/s, max: 1}    # linear speed
  - {name: u2, unit: rad/s, max: 1}  # angular speed
  - {name: u3, unit: m/s, max: 0.5}  # lift speed

# The with-ball locations' box; the free ones give their own (the ball on the table).
# h reaches 2 cm below table height: gravity sags the physical lift a little under 0,
# which must not count as leaving the invariant.
invariant: {l: [0.5, 1.2], phi: [-pi, pi], h: [-0.02, 0.25], l_B: [0.5, 1.2], phi_B: [-pi, pi], h_B: [0.025, 0.3]}

locations:
  - name: free_lin
    description: linear motion without ball
    flow: {l: u1}
    # The free ball lies on the table (its centre at 0.035 m, a release is at most 1 cm up).
    invariant: &free {l: [0.5, 1.2], phi: [-pi, pi], h: [-0.02, 0.25], l_B: [0.5, 1.2], phi_B: [-pi, pi], h_B: [0.03, 0.045]}
  - name: free_rot
    description: rotational motion without ball
    flow: {phi: u2}
    invariant: *free
  - name: free_lift
    description: lift motion without ball
    flow: {h: u3}
    invariant: *free
  - name: lin_in
    description: linear motion with ball, inside the wall
    flow: {l: u1, l_B: u1}
    constraints: &in
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.02}  # the ball is in the gripper
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.02}
      - {terms: {h_B: 1, h: -1}, equals: 0.035, tolerance: 0.01}
      - {variable: l, hi: 0.77}
  - name: rot_in
    description: rotational motion with ball, inside the wall
    flow: {phi: u2, phi_B: u2}
    constraints: *in
  - name: lift_in
    description: lift motion with ball, inside the wall
    flow: {h: u3, h_B: u3}
    constraints: *in
  - name: lin_high
    description: linear motion with the ball lifted over the wall, at any radius
    flow: {l: u1, l_B: u1}
    constraints:
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.02}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.02}
      - {terms: {h_B: 1, h: -1}, equals: 0.035, tolerance: 0.01}
      - {variable: h, lo: 0.14}  # the ball's bottom >= 0.13 m, over the wall's top at 0.12 m
  - name: lift_out
    description: lift motion with ball, outside the wall
    flow: {h: u3, h_B: u3}
    constraints: &out
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.02}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.02}
      - {terms: {h_B: 1, h: -1}, equals: 0.035, tolerance: 0.01}
      - {variable: l, lo: 0.93}
  - name: lin_out
    description: linear motion with ball, outside the wall
    flow: {l: u1, l_B: u1}
    constraints: *out
  - name: rot_out
    description: rotational motion with ball, outside the wall
    flow: {phi: u2, phi_B: u2}
    constraints: *out

# Holding allows twice the grasp's tolerance (0.02 against 0.01): the physical grasp
# may be made at the guard's face and the chain of three joints lets the ball shift by
# millimetres while carried; at 0.01 such a ball left rot_in at once (arm3dof:test:7).
# Grasps only at table height with the gripper at the ball; releases only at table
# height (so the ball is put down, not dropped); linear motion only at phi = 0.
transitions:
  - {from: free_lin, to: free_rot}
  - {from: free_rot, to: free_lin, guard: [{variable: phi, equals: 0, tolerance: 0.01}]}
  - {from: free_lin, to: free_lift}
  - {from: free_lift, to: free_lin}
  - from: free_lin
    to: lin_in
    guard: &grasp_in
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {h_B: 1, h: -1}, equals: 0.035, tolerance: 0.01}
      - {variable: h, hi: 0.01}
      - {variable: l, hi: 0.77}
    reset: &attach {actions: [{attach: ball}]}
  - from: free_lin
    to: lin_out
    guard: &grasp_out
      - {terms: {l: 1, l_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {phi: 1, phi_B: -1}, equals: 0, tolerance: 0.01}
      - {terms: {h_B: 1, h: -1}, equals: 0.035, tolerance: 0.01}
      - {variable: h, hi: 0.01}
      - {variable: l, lo: 0.93}
    reset: *attach
  - {from: free_rot, to: rot_in, guard: *grasp_in, reset: *attach}
  - {from: free_rot, to: rot_out, guard: *grasp_out, reset: *attach}
  - from: lin_in
    to: free_lin
    guard: &down [{variable: h, hi: 0.01}, {variable: h_B, lo: 0.03, hi: 0.045}]
    reset: &detach {actions: [{detach: ball}]}
  - {from: lin_out, to: free_lin, guard: *down, reset: *detach}
  - {from: rot_in, to: free_rot, guard: *down, reset: *detach}
  - {from: rot_out, to: free_rot, guard: *down, reset: *detach}
  - {from: lin_in, to: rot_in}
  - {from: rot_in, to: lin_in, guard: &axis [{variable: phi, equals: 0, tolerance: 0.01}]}
  - {from: lin_out, to: rot_out}
  - {from: rot_out, to: lin_out, guard: *axis}
  - {from: lin_in, to: lift_in}
  - {from: lift_in, to: lin_in}
  - {from: lin_out, to: lift_out}
  - {from: lift_out, to: lin_out}
  # Two-sided guards, 1 cm inside the next invariant: the sequence LP then puts its
  # subgoals inside, not at a face the physics sags across (gravity on the lift).
  - {from: lift_in, to: lin_high, guard: &over [{variable: h, lo: 0.15, hi: 0.25}]}
  - {from: lin_high, to: lift_in, guard: [{variable: l, lo: 0.5, hi: 0.76}]}
  - {from: lift_out, to: lin_high, guard: *over}
  - {from: lin_high, to: lift_out, guard: [{variable: l, lo: 0.94, hi: 1.2}]}

task:
  initial: {location: free_lin, state: {l: 0.5, phi: 0, h: 0, l_B: 0.65, phi_B: 1, h_B: 0.035}}
  final:
    location: free_rot
    state: {l: 1.05, phi: 0, h: 0, l_B: 1.05, phi_B: -1, h_B: 0.035}
    tolerance: {l: 0.01, phi: 0.02, h: 0.01, l_B: 0.01, phi_B: 0.02, h_B: 0.01}

learning:
  initial_reward: -0.1
  time_step: 1/120

# The arm in physics: the turntable (phi) carries a mast along its x axis (l), and
# the mast the gripper up and down (h); all three velocity-controlled. The wall is a
# fixture (static, no joint): the ball touches it unless lifted over it.
# The turntable sits low and the mast is short: Bullet's chain of three joints then
# keeps the held ball within millimetres of the model (a 0.4 m mast let it lag 1 cm);
# lifted, the gripper rises past the turntable (arm bodies touch nothing).
world:
  gravity: [0, 0, -9.81]
  time_step: 1/240
  table: {size: [3, 3, 0.05], top: 0, colour: [0.55, 0.45, 0.35]}
  bodies:
    - {name: base, shape: cylinder, size: [0.08, 0.14], mass: 0, position: [0, 0, 0.07], colour: [0.3, 0.3, 0.35]}
    - {name: turntable, shape: box, size: [1.3, 0.06, 0.04], mass: 1, position: [0.6, 0, 0.16], colour: [0.2, 0.4, 0.8]}
    - {name: mast, shape: box, size: [0.03, 0.03, 0.1], mass: 0.2, position: [0, 0, 0.13], colour: [0.6, 0.6, 0.65]}
    - {name: gripper, shape: box, size: [0.05, 0.07, 0.1], mass: 0.3, position: [0, 0, 0.07], colour: [0.95, 0.8, 0.1]}
    - {name: ball, shape: sphere, size: [0.035], mass: 0.1, position: [0.3512, 0.5469, 0.035], colour: [0.85, 0.1, 0.1]}
    - {name: wall, shape: box, size: [0.04, 0.2, 0.12], mass: 0, position: [0.85, 0, 0.06], colour: [0.45, 0.3, 0.2]}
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
      child: mast
      axis: [1, 0, 0]
      limits: [0.5, 1.2]
      motor: {mode: velocity, input: u1, max_force: 500}
    - name: lift
      type: prismatic
      parent: mast
      child: gripper
      axis: [0, 0, 1]
      limits: [-0.02, 0.25]
      motor: {mode: velocity, input: u3, max_force: 500}
  gripper: gripper
  observe:
    l: {joint: reach, quantity: position}
    phi: {joint: base_yaw, quantity: position}
    h: {joint: lift, quantity: position}
    l_B: {body: ball, quantity: radius}
    phi_B: {body: ball, quantity: azimuth}
    h_B: {body: ball, quantity: z}
  camera: {eye: [1.2, -1.5, 1.0], target: [0.6, 0.15, 0.1], fov: 55}
