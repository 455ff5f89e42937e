# Tools no demonstration shows (models/tools/unseen.yaml): for `tooluse evaluate` of a hypothesis learned on the
# default scene, on random layouts of these shapes. Its tools' places are redrawn by every evaluation episode;
# the ones here only make a valid scenario.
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
  - package://tooluse/tools/unseen.yaml
tools:
  - {name: tool_a, shape: long_hook, x: 0.52, y: -0.28, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_b, shape: middle_hook, x: 0.52, y: -0.52, color: [0.55, 0.20, 0.55, 1.0]}
  - {name: tool_c, shape: rake, x: 0.52, y: -0.66, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_d, shape: thick_handle, x: 0.52, y: -0.84, color: [0.60, 0.45, 0.15, 1.0]}
  - {name: tool_e, shape: f_shape, x: 0.845, y: -0.45, color: [0.16, 0.42, 0.24, 1.0]}
  - {name: tool_f, shape: j_shape, x: 0.86, y: -0.70, color: [0.30, 0.30, 0.65, 1.0]}
