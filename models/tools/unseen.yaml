# Shapes no demonstration has shown: hooks longer, in the middle, on both sides at two places, a handle
# wider than the gripper opens, two hooks on one side (an F), a short handle with its hook at the front (a J).
# A hook's `at` is the distance of its centre from the handle's back end; `end` is a shorthand (back, front,
# middle).
tools:
  long_hook:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.14, width: 0.02, end: back, side: right}]
  middle_hook:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.025, end: middle, side: left}]
  rake:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.04, width: 0.015, at: 0.02, side: both}, {length: 0.04, width: 0.015, at: 0.12, side: both}]
  thick_handle:
    handle_length: 0.30
    handle_width: 0.05
    hooks: [{length: 0.05, width: 0.025, end: back, side: left}]
  f_shape:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.07, width: 0.02, end: back, side: left}, {length: 0.045, width: 0.02, at: 0.11, side: left}]
  j_shape:
    handle_length: 0.24
    handle_width: 0.02
    hooks: [{length: 0.07, width: 0.02, end: front, side: right}]
