# The paper's five candidate tools (Fig. 3b, first set): hooks as wide as or wider than the handle.
# Lengths in metres. A hook's `length` is how far it sticks out from the handle's edge, its `width` its
# extent along the handle; `end` is back (+x, the end that goes into the tube), front or middle.
tools:
  hook_left_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.025, end: back, side: left}]
  hook_right_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.025, end: back, side: right}]
  hooks_both_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.04, width: 0.025, end: back, side: both}]
  stick:
    handle_length: 0.30
    handle_width: 0.02
    hooks: []
  hook_left_front:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.025, end: front, side: left}]
