# The tool tooluse design made for the tube free space 249.6 x 120.3 mm, cube 52.6 mm against the right wall 77.2 mm deep (design.yaml).
# Lengths in metres, as in models/tools/*.yaml.
tools:
  designed_hook_right_back:
    handle_length: 0.261878
    handle_width: 0.012
    thickness: 0.015
    hooks:
    - length: 0.052643
      width: 0.012
      side: right
      at: 0.006
    mass: 0.0702
