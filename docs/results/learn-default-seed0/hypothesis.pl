% The tool_pose hypothesis learned by tooluse learn (Wicaksono & Sammut, Algorithm 2) from default.yaml, seed 0.

% h_s, the most specific hypothesis: the tool_pose clause.
tool_pose(Handle, Hook, Cube, Tube) :-
    fits_across(Hook, Tube),
    in_free_space(Handle, Tube),
    in_free_space(Hook, Tube),
    in_tube(Cube, Tube),
    longer(Handle, Hook),
    longer(Handle, Tube),
    narrower(Handle, Tube),
    narrower(Hook, Tube),
    shorter(Hook, Handle),
    shorter(Hook, Tube),
    attached_end(Handle, Hook, back),
    attached_side(Handle, Hook, Side),
    in_tube_depth(Cube, Tube, _Depth),
    in_tube_side(Cube, Tube, Side),
    touching(Hook, Cube, back).

% h_g, the most general hypothesis: what every tool that works must satisfy.
tool_pose_general(Handle, Hook, Cube, Tube) :-
    attached_end(Handle, Hook, back),
    attached_side(Handle, Hook, Side),
    in_tube_side(Cube, Tube, Side).

% Both bounds with their typing, as tooluse evaluate reads them.
learned(clause(tool_pose(Handle, Hook, Cube, Tube), [fits_across(Hook, Tube), in_free_space(Handle, Tube), in_free_space(Hook, Tube), in_tube(Cube, Tube), longer(Handle, Hook), longer(Handle, Tube), narrower(Handle, Tube), narrower(Hook, Tube), shorter(Hook, Handle), shorter(Hook, Tube), attached_end(Handle, Hook, back), attached_side(Handle, Hook, Side), in_tube_depth(Cube, Tube, _Depth), in_tube_side(Cube, Tube, Side), touching(Hook, Cube, back)], [Handle-handle, Hook-hook, Cube-cube, Tube-tube, back-value(end), Side-value(side), _Depth-value(depth)]), [[attached_end(Handle, Hook, back), attached_side(Handle, Hook, Side), in_tube_side(Cube, Tube, Side)]]).
