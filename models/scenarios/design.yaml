# The robot must design its tool (`tooluse design`): the cube lies against the tube's RIGHT wall
# and only left hooks lie on the table, so no tool satisfies the learned h_g (the hook on the cube's side). Both
# at the back: hook_left_front would be a right hook at the back in its own frame (docs/conventions.md).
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
  side: right
  depth: 0.08
  size: 0.05
tool_sets:
  - package://tooluse/tools/wide_hooks.yaml
  - package://tooluse/tools/narrow_hooks.yaml
tools:
  - {name: tool_a, shape: narrow_hook_left_back, x: 0.60, y: -0.30, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_b, shape: hook_left_back, x: 0.60, y: -0.46, color: [0.55, 0.20, 0.55, 1.0]}
teacher_tool: tool_a
