# The second task: bring the cube within reach. The cube lies beyond the right arm's reach, a low wall block
# against its left side; the goal is its centre inside the zone drawn on the table nearer the robot. The five
# candidate tools of default.yaml; the teacher demonstrates with tool_a (a narrow hook on the left at the back:
# its handle comes down on the cube's open right side, its hook behind the cube).
# The table reaches further than the tube task's and the global camera looks 5 cm further out, so that the cube,
# 0.86 m from the right shoulder's axis (the arm reaches 0.79 m pointing down), is in view; tool_e lies nearer the
# robot than in default.yaml, where the arm cannot take it.
task: reach
seed: 0
plant_config:
  time_step: 0.005
  discrete_contact_approximation: sap
  contact_model: hydroelastic_with_fallback
table:
  x_min: 0.30
  x_max: 1.10
  y_min: -1.00
  y_max: 0.20
zone:
  x: 0.71
  y: -0.09
  yaw_deg: 15.0
  length: 0.14
  width: 0.20
cube:
  side: left
  depth: 0.10
  size: 0.05
wall:
  length: 0.08
  width: 0.03
  height: 0.03
  mass: 2.0
tool_sets:
  - package://tooluse/tools/wide_hooks.yaml
  - package://tooluse/tools/narrow_hooks.yaml
tools:
  - {name: tool_a, shape: narrow_hook_left_back, x: 0.60, y: -0.30, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_b, shape: hook_right_back, x: 0.60, y: -0.44, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_c, shape: hooks_both_back, x: 0.60, y: -0.59, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_d, shape: stick, x: 0.60, y: -0.72, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_e, shape: hook_left_front, x: 0.52, y: -0.84, color: [0.16, 0.42, 0.24, 1.0]}
teacher_tool: tool_a
global_camera:
  name: global_camera
  width: 800
  height: 600
  focal: {x: 930.0, y: 930.0}
  fps: 2.0
  clipping_near: 0.02
  clipping_far: 5.0
  z_near: 0.0202
  z_far: 4.95
  renderer_name: vtk
  X_PB:
    translation: [0.70, -0.45, 1.10]
    rotation: !Rpy {deg: [180.0, 0.0, -90.0]}
