/*  Tests of the constraint solver on hand-written primitive states.
    Run alone: swipl -q -g run_tests -t halt prolog/solver.plt

    The tube's free floor is x 0.60..0.89, y -0.11..0.01; the cube (0.05 side) sits against the left
    (y -0.04..0.01) or the right wall (y -0.11..-0.06), 0.08 behind the mouth (x 0.68..0.73), or deep
    against the back (x 0.83..0.88). The held tool lies on the table, its hook 0.03 wide, 0.05 long.
*/
:- use_module(solver).
:- use_module(world).
:- use_module(actions).
:- use_module(library(plunit)).
:- use_module(library(lists)).

tube_object(tube(tube, box(0.60, -0.12, 0.90, 0.02), box(0.60, -0.11, 0.89, 0.01))).

cube_object(left, cube(cube, box(0.68, -0.04, 0.73, 0.01))).
cube_object(right, cube(cube, box(0.68, -0.11, 0.73, -0.06))).
cube_object(deep, cube(cube, box(0.83, -0.04, 0.88, 0.01))).

% tool_1 has its hook on the left at the back end, tool_2 on the right.
tool_object(left, tool(tool_1, box(0.42, -0.32, 0.72, -0.25), box(0.42, -0.32, 0.72, -0.30),
                       [box(0.69, -0.30, 0.72, -0.25)])).
tool_object(right, tool(tool_2, box(0.42, -0.47, 0.72, -0.40), box(0.42, -0.42, 0.72, -0.40),
                        [box(0.69, -0.47, 0.72, -0.42)])).
% tool_3: hooks 0.06 long on both sides, 0.14 across: wider than the tube.
tool_object(wide_t, tool(tool_3, box(0.42, -0.52, 0.72, -0.38), box(0.42, -0.46, 0.72, -0.44),
                         [box(0.69, -0.44, 0.72, -0.38), box(0.69, -0.52, 0.72, -0.46)])).

% world(+CubePlace, +ToolName, +Held): the tube, the cube and one tool.
world(CubePlace, ToolName, Held) :-
    tube_object(Tube), cube_object(CubePlace, Cube), tool_object(ToolName, Tool),
    replace_objects([Tube, Cube, Tool], Held).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

restore_default :-
    default_hypothesis(Hypothesis),
    set_tool_pose_hypothesis(Hypothesis).

close_to(Expected, Actual) :- abs(Expected - Actual) < 1.0e-6.

% moved_tool(+ToolName, +Dx, +Dy, -Tool): the tool's object term after moving it by (Dx, Dy).
moved_tool(ToolName, Dx, Dy, tool(Id, Box, Handle, Hooks)) :-
    tool_object(ToolName, tool(Id, Box0, Handle0, Hooks0)),
    maplist(shifted(Dx, Dy), [Box0, Handle0|Hooks0], [Box, Handle|Hooks]).

shifted(Dx, Dy, box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :-
    A0 is X0 + Dx, A1 is X1 + Dx, B0 is Y0 + Dy, B1 is Y1 + Dy.

:- begin_tests(solver, [setup(restore_default)]).

% The hook's front face goes to the cube's back face x 0.73 (Dx 0.04); across, the handle may lie
% from the cube's side (Dy <= 0.26) down to where the hook still overlaps the cube by the tolerance
% (Dy >= 0.215): the middle is 0.2375.
test(cube_on_the_left) :-
    world(left, left, [tool_1]),
    position_goal(position_tool(tool_1, tool_1_hook_1, cube, tube), pose(Dx, Dy, Dropped)),
    assertion(close_to(0.04, Dx)),
    assertion(close_to(0.2375, Dy)),
    assertion(Dropped == []).

% Right: the handle above the cube (Dy >= 0.36), the hook over it (Dy <= 0.405).
test(cube_on_the_right) :-
    world(right, right, [tool_2]),
    position_goal(position_tool(tool_2, tool_2_hook_1, cube, tube), pose(Dx, Dy, Dropped)),
    assertion(close_to(0.04, Dx)),
    assertion(close_to(0.3825, Dy)),
    assertion(Dropped == []).

test(the_pose_makes_the_placement_hold) :-
    world(left, left, [tool_1]),
    position_goal(position_tool(tool_1, tool_1_hook_1, cube, tube), pose(Dx, Dy, [])),
    tube_object(Tube), cube_object(left, Cube), moved_tool(left, Dx, Dy, Moved),
    replace_objects([Tube, Cube, Moved], [tool_1]),
    assertion(touching(tool_1_hook_1, cube, back)),
    assertion(in_free_space(tool_1_handle, tube)),
    assertion(in_free_space(tool_1_hook_1, tube)),
    assertion(tool_pose(tool_1_handle, tool_1_hook_1, cube, tube)).

% Deep in the tube the hook (0.03 wide) cannot reach behind the cube (back face at 0.88) without
% passing the back wall (0.89): touching is dropped and reported; the walls still hold.
test(unsatisfiable_constraint_is_dropped) :-
    world(deep, left, [tool_1]),
    position_goal(position_tool(tool_1, tool_1_hook_1, cube, tube), pose(Dx, Dy, Dropped)),
    assertion(Dropped == [touching(tool_1_hook_1, cube, back)]),
    assertion(close_to(0.17, Dx)),                         % up to the back wall
    assertion(close_to(0.235, Dy)).                        % middle of the walls and the cube's side

test(no_constraint_can_hold) :-
    world(left, wide_t, []),
    solve_placement([between_walls(tool_3, tube)], Pose),
    assertion(Pose == no_pose(dropped([between_walls(tool_3, tube)]))).

test(literal_without_numeric_form_is_dropped) :-
    world(left, left, [tool_1]),
    solve_placement([before_back_wall(tool_1, tube), away_from(tool_1, cube)], pose(Dx, _, Dropped)),
    assertion(Dropped == [away_from(tool_1, cube)]),
    assertion(close_to(0.17, Dx)).

test(learned_placement_literal_is_solved, [cleanup(restore_default)]) :-
    set_tool_pose_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_free_space(H, T),
                              touching(K, C, back)]),
    world(left, left, [tool_1]),
    position_goal(position_tool(tool_1, tool_1_hook_1, cube, tube), pose(Dx, Dy, Dropped)),
    assertion(Dropped == []),
    assertion(close_to(0.04, Dx)),
    assertion(close_to(0.2375, Dy)).

test(preconditions_false_without_the_tool_in_hand, [true(Pose == no_pose(preconditions_false))]) :-
    world(left, left, []),
    position_goal(position_tool(tool_1, tool_1_hook_1, cube, tube), Pose).

test(wrong_side_hook_fails_the_conditions, [true(Pose == no_pose(preconditions_false))]) :-
    world(left, right, [tool_2]),
    position_goal(position_tool(tool_2, tool_2_hook_1, cube, tube), Pose).

test(unknown_object, [error(existence_error(object, tool_9))]) :-
    world(left, left, [tool_1]),
    position_goal(position_tool(tool_9, tool_1_hook_1, cube, tube), _).

test(not_a_position_action, [error(domain_error(position_tool_action, pull_cube(tool_1, k, cube, tube)))]) :-
    world(left, left, [tool_1]),
    position_goal(pull_cube(tool_1, k, cube, tube), _).

:- end_tests(solver).
