/*  Tests of design.pl. Run alone with: swipl -q -g run_tests -t halt prolog/design.plt

    The scene is the default scenario's: a tube 0.25 deep and 0.12 wide inside, the 0.05 cube against
    one wall, its front face 0.08 behind the mouth. The limits are Baxter's: the gripper opens 0.0417,
    the design keeps 0.008 of it for the fingertips, and 0.12 of handle in front of the mouth for the
    grasp (GRASP_OFFSET 0.10, the fingers and a gap); parts 0.015 thick and at least 0.01 wide; 0.003
    from walls and cube; 0.002 of margin over the perception tolerance.

    The designs are checked against the literals' definitions: the designed tool, built as boxes
    (here, independently of design.pl) and placed where the design says, is put in world.pl, which
    evaluates every literal of the clause; and the constraint solver (solver.pl) must then place it
    with no literal dropped.
*/
:- use_module(design).
:- use_module(world).
:- use_module(solver).
:- use_module(actions).
:- use_module(learner).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

limits(limits(0.041666, 0.008, 0.12, 0.015, 0.01, 0.003, 0.002)).

scene(Side, scene(0.25, 0.12, 0.05, Side, 0.08)).

% version_space(+Hs, +Hg, -VersionSpace): the version space of a learned clause; Hs and Hg are lists
% of body literals over the head's variables, G = [Hg] as learner:read_hypothesis_file/2 gives it.
version_space(Head, Hs, Hg, version_space(clause(Head, Hs, Types), [Hg], [], [])) :-
    Head = tool_pose(H, K, C, T),
    Types = [H-handle, K-hook, C-cube, T-tube].

% The paper's clause (section 3) as learning might leave it: h_g holds the hook on the cube's side;
% h_s adds the back end, the hook narrower than the handle and where the tool was put.
learned_clause(VS) :-
    Head = tool_pose(H, K, C, T),
    Side = [in_tube_side(C, T, S), attached_side(H, K, S)],
    append(Side, [attached_end(H, K, back), narrower(K, H), touching(K, C, back),
                  in_free_space(H, T), in_tube(C, T)], Hs),
    version_space(Head, Hs, Side, VS).

design(VS, Scene, Result) :-
    limits(Limits),
    design_tool(VS, Scene, Limits, Result).

% The designed tool, built as world.pl's boxes: the handle centred at placement(X, Y); a hook's
% centre At from the handle's back end, sticking out Length from the edge on its side.
tool_object(tool(L, W, _, Hooks), placement(X, Y), tool(tool, Box, Handle, HookBoxes)) :-
    HX0 is X - L / 2, HX1 is X + L / 2, HY0 is Y - W / 2, HY1 is Y + W / 2,
    Handle = box(HX0, HY0, HX1, HY1),
    maplist(hook_box(Handle), Hooks, HookBoxes),
    foldl(enclose, HookBoxes, Handle, Box).

hook_box(box(_, HY0, HX1, HY1), hook(Side, At, Length, Width), box(X0, Y0, X1, Y1)) :-
    X0 is HX1 - At - Width / 2, X1 is HX1 - At + Width / 2,
    (   Side == left -> Y0 = HY1, Y1 is HY1 + Length ; Y1 = HY0, Y0 is HY0 - Length ).

enclose(box(A0, B0, A1, B1), box(C0, D0, C1, D1), box(E0, F0, E1, F1)) :-
    E0 is min(A0, C0), F0 is min(B0, D0), E1 is max(A1, C1), F1 is max(B1, D1).

% The tube (walls 0.012 thick) and the cube in the tube's frame, mouth at x = 0, axis at y = 0.
scene_objects(scene(Length, Width, Size, Side, Depth), [Tube, cube(cube, box(Depth, CY0, CX1, CY1))]) :-
    Half is Width / 2, Outer is Half + 0.012, Back is Length + 0.012,
    Right is -Half, OuterRight is -Outer,
    Tube = tube(tube, box(0, OuterRight, Back, Outer), box(0, Right, Length, Half)),
    CX1 is Depth + Size,
    (   Side == left -> CY1 = Half, CY0 is Half - Size ; CY0 = Right, CY1 is CY0 + Size ).

% in_world(+Scene, +Tool, +Placement, -World): the world of the scene and the held tool there (its boxes
% in W made world.pl's object terms by aligned_object/2; the gripper as in limits/1).
in_world(Scene, Tool, Placement, world(Aligned, [held(tool, 1)], gripper(0.041666, 0.003))) :-
    scene_objects(Scene, Objects),
    tool_object(Tool, Placement, ToolObject),
    append(Objects, [ToolObject], All),
    maplist(aligned_object, All, Aligned).

% every_literal_holds(+World, +VS): every body literal of h_s holds in World, the head being the tool's.
every_literal_holds(World, version_space(clause(Head, Hs, _), _, _, _)) :-
    copy_term(Head-Hs, tool_pose(tool_grasp_1, tool_hook_1, cube, tube)-Literals),
    forall(member(L, Literals), assertion(holds(tube, World, L))).

:- begin_tests(design).

test(the_design_satisfies_every_literal_in_world_terms) :-
    learned_clause(VS),
    forall(member(Side, [left, right]),
           ( scene(Side, Scene),
             design(VS, Scene, design(Tool, _, Placement, _)),
             in_world(Scene, Tool, Placement, World),
             every_literal_holds(World, VS) )).

test(the_design_meets_the_tube_and_the_gripper) :-
    learned_clause(VS),
    scene(left, Scene),
    design(VS, Scene, design(Tool, _, Placement, _)),
    Tool = tool(_, W, _, _),
    tool_object(Tool, Placement, tool(_, box(_, Y0, X1, Y1), box(HX0, _, _, HY1), [box(KX0, _, _, _)])),
    limits(limits(Opening, FingerMargin, Outside, _, _, Clearance, _)),
    assertion(W =< Opening - FingerMargin),
    assertion(Y0 >= -0.06 + Clearance - 1.0e-9),           % between the walls, with the clearance
    assertion(Y1 =< 0.06 - Clearance + 1.0e-9),
    assertion(X1 =< 0.25 - Clearance),                     % before the back wall
    assertion(HY1 =< 0.01 - Clearance + 1.0e-9),           % beside the cube (y 0.01..0.06)
    assertion(KX0 >= 0.13 - 1.0e-9),                       % the hook behind it (x 0.08..0.13)
    assertion(HX0 =< -Outside + 1.0e-9).                   % the grasp in front of the mouth

test(the_solver_places_the_designed_tool_keeping_every_literal) :-
    learned_clause(VS),
    VS = version_space(clause(Head, Hs, _), _, _, _),
    scene(right, Scene),
    design(VS, Scene, design(Tool, _, _, _)),
    in_world(Scene, Tool, placement(-0.40, -0.30), Held),  % held, in front of the tube
    % the tube's frame is W here: the solver's pose is the handle's centre, aligned with the tube
    position_goal(tube, [Head|Hs], Held, position_tool(tool, tool_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(Dropped == []),
    in_world(Scene, Tool, placement(X, Y), Placed),
    every_literal_holds(Placed, VS).

test(cube_against_the_left_wall_gives_a_left_hook) :-
    learned_clause(VS),
    scene(left, Scene),
    design(VS, Scene, design(tool(_, _, _, [hook(Side, _, _, _)]), _, _, _)),
    Side == left.

test(cube_against_the_right_wall_gives_a_right_hook) :-
    learned_clause(VS),
    scene(right, Scene),
    design(VS, Scene, design(tool(_, _, _, [hook(Side, _, _, _)]), _, _, _)),
    Side == right.

% Least material: the hook flush with the back end, every part at its least width but the handle,
% which the learned narrower(hook, handle) makes wider than the hook by the tolerance and the margin;
% the handle just long enough to reach behind the cube from the grasp; the hook across the cube.
test(the_design_has_the_least_material) :-
    learned_clause(VS),
    scene(left, Scene),
    design(VS, Scene, design(Tool, _, _, Minimality)),
    assertion(Tool == tool(0.26, 0.017, 0.015, [hook(left, 0.005, 0.05, 0.01)])),
    assertion(Minimality == least).

% Each dimension 1 mm smaller breaks the constraint that set it; the design itself fits.
test(a_smaller_tool_violates_a_constraint) :-
    learned_clause(VS),
    scene(left, Scene),
    limits(Limits),
    design(VS, Scene, design(Tool, _, _, _)),
    assertion(check_tool(VS, Scene, Limits, Tool, fits(_))),
    Tool = tool(L, W, Th, [hook(S, At, K, V)]),
    L1 is L - 0.001, W1 is W - 0.001, K1 is K - 0.001, V1 is V - 0.001, At1 is V1 / 2,
    forall(member(Smaller-Broken,
                  [ tool(L1, W, Th, [hook(S, At, K, V)])-grip_outside_tube,
                    tool(L, W1, Th, [hook(S, At, K, V)])-assumed(narrower(hook, handle)),
                    tool(L, W, Th, [hook(S, At, K1, V)])-hook_spans_cube,
                    tool(L, W, Th, [hook(S, At1, K, V1)])-least_width(hook) ]),
           ( check_tool(VS, Scene, Limits, Smaller, no_design(conflict(Names))),
             assertion(memberchk(Broken, Names)) )).

% The constraints of a design: the physical ones, h_g's literals and h_s's others, in that order, for
% the tool's side, whether it meets them (the design) or not (1 mm shorter); none for a hook on
% the side h_g rules out.
test(the_constraints_of_a_design_are_named) :-
    learned_clause(VS),
    scene(left, Scene),
    limits(Limits),
    design(VS, Scene, design(Tool, _, _, _)),
    tool_constraints(VS, Scene, Limits, Tool, Names),
    assertion(Names == [least_width(handle), least_width(hook), hook_on_handle, gripper_holds(handle),
                        between_walls, beside_cube, hook_behind_cube, hook_spans_cube, before_back_wall,
                        grip_outside_tube, learned(attached_side(handle, hook, left)),
                        assumed(attached_end(handle, hook, back)), assumed(narrower(hook, handle)),
                        assumed(touching(hook, cube, back)), assumed(in_free_space(handle, tube))]),
    Tool = tool(L, W, Th, [hook(S, At, K, V)]),
    L1 is L - 0.001,
    tool_constraints(VS, Scene, Limits, tool(L1, W, Th, [hook(S, At, K, V)]), Shorter),
    assertion(Shorter == Names),
    assertion(\+ tool_constraints(VS, Scene, Limits, tool(L, W, Th, [hook(right, At, K, V)]), _)).

% A hook 0.012 from the back end (its back face 0.007 from it) is not at the back end for world.pl.
test(a_tool_that_breaks_a_learned_literal_does_not_fit) :-
    learned_clause(VS),
    scene(left, Scene),
    limits(Limits),
    check_tool(VS, Scene, Limits, tool(0.27, 0.017, 0.015, [hook(left, 0.012, 0.05, 0.01)]), Result),
    Result = no_design(conflict(Names)),
    assertion(memberchk(assumed(attached_end(handle, hook, back)), Names)).

test(an_untested_literal_is_imposed_and_reported_as_an_assumption) :-
    learned_clause(VS),
    scene(left, Scene),
    design(VS, Scene, design(tool(_, W, _, [hook(_, _, _, V)]), Assumptions, _, _)),
    assertion(Assumptions == [attached_end(handle, hook, back), narrower(hook, handle),
                              touching(hook, cube, back), in_free_space(handle, tube)]),
    tolerance(T),
    assertion(V < W - T).

test(a_tested_literal_is_no_assumption) :-
    Head = tool_pose(H, K, _, _),
    version_space(Head, [narrower(K, H)], [narrower(K, H)], VS),
    scene(left, Scene),
    design(VS, Scene, design(_, Assumptions, _, _)),
    Assumptions == [].

test(without_the_literal_the_handle_is_as_narrow_as_it_may_be) :-
    version_space(tool_pose(_, _, _, _), [], [], VS),
    scene(left, Scene),
    design(VS, Scene, design(tool(_, W, _, [hook(_, At, _, V)]), [], _, least)),
    assertion(W == 0.01),
    assertion(At =:= V / 2).                               % the design's choice of end: the back

test(a_middle_hook_is_in_the_middle_as_world_judges_it) :-
    Head = tool_pose(H, K, C, _),
    version_space(Head, [attached_end(H, K, middle), touching(K, C, back)], [attached_end(H, K, middle)], VS),
    scene(left, Scene),
    design(VS, Scene, design(Tool, _, Placement, _)),
    in_world(Scene, Tool, Placement, World),
    every_literal_holds(World, VS).

% A small cube asks for a short hook, but the hook's centre must still lie to its side of the handle's
% by the tolerance and the margin, as geometry.pl's attached_side asks: the hook is made that long.
test(a_hook_is_long_enough_to_lie_on_its_side) :-
    Head = tool_pose(H, K, _, _),
    version_space(Head, [attached_side(H, K, left)], [attached_side(H, K, left)], VS),
    design_tool(VS, scene(0.25, 0.12, 0.01, left, 0.08), limits(0.041666, 0.008, 0.12, 0.015, 0.002, 0.0, 0.0045),
                design(tool(_, W, _, [hook(left, _, Length, _)]), _, _, _)),
    tolerance(T),
    assertion(W / 2 + Length / 2 >= T + 0.0045 - 1.0e-6).

% The gap between the cube and the far wall, 0.015, less the clearance on each side, leaves less
% than the narrowest handle.
test(a_tube_too_narrow_for_any_handle_names_the_conflict) :-
    learned_clause(VS),
    design(VS, scene(0.25, 0.065, 0.05, left, 0.08), Result),
    assertion(Result == no_design(conflict([least_width(handle), between_walls, beside_cube]))).

% The handle fits beside the cube, but handle and hook together do not fit across the tube. The
% clause leaves the side free: the conflict reported is that of the hook on the cube's side.
test(a_learned_size_relation_that_cannot_hold_names_the_literal) :-
    Head = tool_pose(_, K, _, T),
    version_space(Head, [fits_across(K, T)], [fits_across(K, T)], VS),
    design_tool(VS, scene(0.25, 0.065, 0.05, right, 0.08),
                limits(0.041666, 0.008, 0.12, 0.015, 0.01, 0.002, 0.002), Result),
    Result = no_design(conflict(Names)),
    assertion(memberchk(learned(fits_across(hook, tube)), Names)).

% The cube's back face 0.24 behind the mouth: a hook 0.01 wide behind it passes the back wall's
% clearance (0.247).
test(a_cube_at_the_back_wall_leaves_no_room_for_the_hook) :-
    learned_clause(VS),
    design(VS, scene(0.25, 0.12, 0.05, left, 0.19), Result),
    assertion(Result == no_design(conflict([least_width(hook), hook_on_handle, hook_behind_cube,
                                            before_back_wall]))).

test(a_hook_on_the_wall_side_cannot_reach_behind_the_cube) :-
    Head = tool_pose(H, K, _, _),
    version_space(Head, [attached_side(H, K, right)], [attached_side(H, K, right)], VS),
    scene(left, Scene),
    design(VS, Scene, no_design(conflict(Names))),
    assertion(memberchk(learned(attached_side(handle, hook, right)), Names)),
    assertion(memberchk(hook_spans_cube, Names)).

test(a_front_hook_cannot_reach_behind_the_cube_from_the_grasp) :-
    Head = tool_pose(H, K, _, _),
    version_space(Head, [attached_end(H, K, front)], [attached_end(H, K, front)], VS),
    scene(left, Scene),
    design(VS, Scene, Result),
    assertion(Result == no_design(conflict([hook_behind_cube, grip_outside_tube,
                                            learned(attached_end(handle, hook, front))]))).

% The cube on the right, and deep (its centre 0.175 behind the mouth, the free space's middle 0.125).
test(a_configuration_the_clause_excludes_is_named) :-
    Head = tool_pose(_, _, C, T),
    version_space(Head, [in_tube_side(C, T, left), in_tube_depth(C, T, shallow)],
                  [in_tube_side(C, T, left)], VS),
    design(VS, scene(0.25, 0.12, 0.05, right, 0.08), Right),
    assertion(Right == no_design(configuration_fails(learned(in_tube_side(cube, tube, left))))),
    design(VS, scene(0.25, 0.12, 0.05, left, 0.15), Deep),
    assertion(Deep == no_design(configuration_fails(assumed(in_tube_depth(cube, tube, shallow))))),
    design(VS, scene(0.25, 0.12, 0.05, left, 0.08), Shallow),
    assertion(Shallow = design(_, [], _, least)).

% Parts at least 0.03 wide: a handle wider than the hook by the tolerance and the margin is wider
% than the gripper can hold.
test(a_handle_the_gripper_cannot_hold_names_the_conflict) :-
    Head = tool_pose(H, K, _, _),
    version_space(Head, [narrower(K, H)], [narrower(K, H)], VS),
    scene(left, Scene),
    design_tool(VS, Scene, limits(0.041666, 0.008, 0.12, 0.015, 0.03, 0.003, 0.002), Result),
    assertion(Result == no_design(conflict([least_width(hook), gripper_holds(handle),
                                            learned(narrower(hook, handle))]))).

test(a_bad_limit_names_the_field, [error(domain_error(non_negative, clearance = -0.001))]) :-
    learned_clause(VS),
    scene(left, Scene),
    design_tool(VS, Scene, limits(0.041666, 0.008, 0.12, 0.015, 0.01, -0.001, 0.002), _).

test(a_cube_outside_the_tube_names_the_field, [error(domain_error(inside_the_tube, cube_depth = 0.22))]) :-
    learned_clause(VS),
    design(VS, scene(0.25, 0.12, 0.05, left, 0.22), _).

test(a_literal_the_design_does_not_know_is_named,
     [error(domain_error(tool_pose_literal, gripping(handle)))]) :-
    Head = tool_pose(H, _, _, _),
    version_space(Head, [gripping(H)], [], VS),
    scene(left, Scene),
    design(VS, Scene, _).

test(the_hypothesis_file_gives_the_same_design) :-
    learned_clause(VS),
    scene(right, Scene),
    limits(Limits),
    tmp_file_stream(text, File, Stream), close(Stream),
    write_hypothesis_file(File, VS, 'a test'),
    design_from_file(File, Scene, Limits, FromFile),
    delete_file(File),
    design(VS, Scene, Direct),
    FromFile == Direct.

:- end_tests(design).
