# The second set of candidates (Fig. 3b): five shapes like the first set's, with hooks narrower than their
# handles; its hook at the wrong end is on the right.
tools:
  narrow_hook_left_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.012, end: back, side: left}]
  narrow_hook_right_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.012, end: back, side: right}]
  narrow_hooks_both_back:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.04, width: 0.012, end: back, side: both}]
  narrow_stick:
    handle_length: 0.30
    handle_width: 0.016
    hooks: []
  narrow_hook_right_front:
    handle_length: 0.30
    handle_width: 0.02
    hooks: [{length: 0.05, width: 0.012, end: front, side: right}]
