# The paper's learning experiment: five candidate tools with narrow and wide hooks on the table beside
# a narrow tube; the cube starts against the tube's left inner wall. The teacher demonstrates with tool_a.
seed: 0
plant_config:
  time_step: 0.005
  discrete_contact_approximation: sap
  contact_model: hydroelastic_with_fallback
tube:
  mouth_x: 0.60
  center_y: -0.12
  inner_length: 0.25
  inner_width: 0.12
cube:
  side: left
  depth: 0.08
  size: 0.05
tool_sets:
  - package://tooluse/tools/wide_hooks.yaml
  - package://tooluse/tools/narrow_hooks.yaml
tools:
  - {name: tool_a, shape: narrow_hook_left_back, x: 0.60, y: -0.30, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_b, shape: hook_right_back, x: 0.60, y: -0.44, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_c, shape: hooks_both_back, x: 0.60, y: -0.59, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_d, shape: stick, x: 0.60, y: -0.72, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_e, shape: hook_left_front, x: 0.60, y: -0.84, color: [0.16, 0.42, 0.24, 1.0]}
teacher_tool: tool_a
