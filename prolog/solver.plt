/*  Tests of the constraint solver on hand-written worlds.
    Run alone: swipl -q -g run_tests -t halt prolog/solver.plt

    In the tube's frame U (metres): the free floor is x 0..0.29, y -0.06..0.06; the cube (0.05 side)
    sits against the left (y 0.01..0.06) or the right wall (y -0.06..-0.01), 0.08 behind the mouth
    (x 0.08..0.13), or deep against the back (x 0.23..0.28). The held tool's handle is 0.30 x 0.02 in its
    frame T, its hook 0.03 wide and 0.05 long at the back end. The solver's pose is where T goes in U,
    aligned with it. The tube stands at X_WU = (0.60, -0.05, 0) unless a test turns it.
*/
:- use_module(solver).
:- use_module(world).
:- use_module(actions).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

tube_object(tube(tube, pose(0.0, 0.0, 0.0), box(0.0, -0.07, 0.30, 0.07), box(0.0, -0.06, 0.29, 0.06))).

cube_object(Place, cube(cube, Pose, box(-0.025, -0.025, 0.025, 0.025))) :- cube_at(Place, Pose).
cube_at(left, pose(0.105, 0.035, 0.0)).
cube_at(right, pose(0.105, -0.035, 0.0)).
cube_at(deep, pose(0.255, 0.035, 0.0)).

% tool_object(Name, Pose, Tool): tool_1 has its hook on the left at the back end, tool_2 on the right;
% tool_3 hooks 0.06 long on both sides, 0.14 across: wider than the tube.
tool_object(left, Pose, tool(tool_1, Pose, box(-0.15, -0.01, 0.15, 0.01), [box(0.12, 0.01, 0.15, 0.06)])).
tool_object(right, Pose, tool(tool_2, Pose, box(-0.15, -0.01, 0.15, 0.01), [box(0.12, -0.06, 0.15, -0.01)])).
tool_object(wide_t, Pose, tool(tool_3, Pose, box(-0.15, -0.01, 0.15, 0.01),
                               [box(0.12, 0.01, 0.15, 0.07), box(0.12, -0.07, 0.15, -0.01)])).

% On the table in front of the tube, in U.
table_pose(pose(-0.30, -0.25, 0.0)).

% placed(+X_WU, +Object, -ObjectW): an object of U's scene with U at X_WU.
placed(pose(X, Y, Yaw), Object, Placed) :-
    Object =.. [Kind, Id, pose(OX, OY, OYaw)|Boxes],
    WX is X + cos(Yaw) * OX - sin(Yaw) * OY,
    WY is Y + sin(Yaw) * OX + cos(Yaw) * OY,
    WYaw is Yaw + OYaw,
    Placed =.. [Kind, Id, pose(WX, WY, WYaw)|Boxes].

world_at(X_WU, Objects, Held, world(Placed, Held, gripper(0.041666, 0.003))) :-
    maplist(placed(X_WU), Objects, Placed).

% world(+CubePlace, +ToolName, +Held, -World): the tube, the cube and one tool on the table.
world(CubePlace, ToolName, Held, World) :-
    table_pose(Pose),
    scene(pose(0.60, -0.05, 0.0), CubePlace, ToolName, Pose, Held, World).

scene(X_WU, CubePlace, ToolName, ToolPose, Held, World) :-
    tube_object(Tube), cube_object(CubePlace, Cube), tool_object(ToolName, ToolPose, Tool),
    world_at(X_WU, [Tube, Cube, Tool], Held, World).

goal(World, Action, Pose) :-
    default_hypothesis(Hyp),
    position_goal(tube, Hyp, World, Action, Pose).

view(World, View) :- world_view(tube, World, tube, View).

close_to(Expected, Actual) :- abs(Expected - Actual) < 1.0e-6.

:- begin_tests(solver).

% The hook's front face goes to the cube's back face x 0.13 (X 0.01); across, the handle may lie from
% the cube's side (Y <= 0) down to where the hook still overlaps the cube by the tolerance (Y >= -0.045):
% the middle is -0.0225.
test(cube_on_the_left) :-
    world(left, left, [held(tool_1, 1)], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(close_to(0.01, X)),
    assertion(close_to(-0.0225, Y)),
    assertion(Dropped == []).

% Right: the handle beside the cube (Y >= 0), the hook over it (Y <= 0.045).
test(cube_on_the_right) :-
    world(right, right, [held(tool_2, 1)], World),
    goal(World, position_tool(tool_2, tool_2_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(close_to(0.01, X)),
    assertion(close_to(0.0225, Y)),
    assertion(Dropped == []).

test(the_pose_makes_the_placement_hold) :-
    world(left, left, [held(tool_1, 1)], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube), pose(X, Y, [])),
    scene(pose(0.60, -0.05, 0.0), left, left, pose(X, Y, 0.0), [held(tool_1, 1)], Moved),
    abstract_state(tube, Moved, State),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), State)),
    assertion(memberchk(in_free_space(tool_1_grasp_1, tube), State)),
    assertion(memberchk(in_free_space(tool_1_hook_1, tube), State)).

% A hook at the front on the left of T (tool_4, say hook_left_front) held in grasp 2, the hand at T's +x
% end: in that grasp's frame the hook is at the back, on the right. The pose is the grasp frame's, T turned
% half a turn from it; put there, the hook is against the back of a cube on the right.
test(the_pose_is_the_held_grasps) :-
    Front = tool(tool_4, pose(-0.30, -0.25, 0.0), box(-0.15, -0.01, 0.15, 0.01), [box(-0.15, 0.01, -0.12, 0.06)]),
    tube_object(Tube), cube_object(right, Cube),
    world_at(pose(0.60, -0.05, 0.0), [Tube, Cube, Front], [held(tool_4, 2)], World),
    goal(World, position_tool(tool_4, tool_4_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(Dropped == []),
    assertion(close_to(0.01, X)),
    assertion(close_to(0.0225, Y)),
    Turned is pi,
    Front = tool(_, _, Handle, Hooks),
    world_at(pose(0.60, -0.05, 0.0), [Tube, Cube, tool(tool_4, pose(X, Y, Turned), Handle, Hooks)],
             [held(tool_4, 2)], Moved),
    abstract_state(tube, Moved, State),
    assertion(memberchk(touching(tool_4_hook_1, cube, back), State)),
    assertion(memberchk(attached_end(tool_4_grasp_2, tool_4_hook_1, back), State)),
    assertion(memberchk(attached_side(tool_4_grasp_2, tool_4_hook_1, right), State)).

% The tube turned by 30 degrees, the tool held at another yaw: the pose in U is the same, and the tool
% put there (X_WT = X_WU X_UT, the tube's yaw) has its hook against the cube's back face in U.
test(a_tube_at_30_degrees) :-
    Yaw is pi / 6,
    X_WU = pose(0.60, -0.05, Yaw),
    scene(X_WU, left, left, pose(-0.25, -0.20, 0.4), [held(tool_1, 1)], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(Dropped == []),
    assertion(close_to(0.01, X)),
    assertion(close_to(-0.0225, Y)),
    scene(X_WU, left, left, pose(X, Y, 0.0), [held(tool_1, 1)], Moved),
    Moved = world(Placed, _, _),
    memberchk(tool(tool_1, pose(_, _, ToolYaw), _, _), Placed),
    assertion(close_to(Yaw, ToolYaw)),
    abstract_state(tube, Moved, State),
    default_hypothesis([tool_pose(tool_1_grasp_1, tool_1_hook_1, cube, tube)|Body]),
    forall(member(L, Body), assertion(memberchk(L, State))),
    assertion(memberchk(in_free_space(tool_1_grasp_1, tube), State)).

% Deep in the tube the hook (0.03 wide) cannot reach behind the cube (back face at 0.28) without
% passing the back wall (0.29): touching is dropped and reported; the walls still hold.
test(unsatisfiable_constraint_is_dropped) :-
    world(deep, left, [held(tool_1, 1)], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(Dropped == [touching(tool_1_hook_1, cube, back)]),
    assertion(close_to(0.14, X)),                          % up to the back wall
    assertion(close_to(-0.025, Y)).                        % middle of the walls and the cube's side

test(no_constraint_can_hold) :-
    world(left, wide_t, [], World),
    view(World, View),
    solve_placement(View, tool_3, [between_walls(tool_3, tube)], Pose),
    assertion(Pose == no_pose(dropped([between_walls(tool_3, tube)]))).

test(literal_without_numeric_form_is_dropped) :-
    world(left, left, [held(tool_1, 1)], World),
    view(World, View),
    solve_placement(View, tool_1, [before_back_wall(tool_1, tube), away_from(tool_1, cube)], pose(X, _, Dropped)),
    assertion(Dropped == [away_from(tool_1, cube)]),
    assertion(close_to(0.14, X)).

test(unbounded_stays_where_it_is) :-
    world(left, left, [held(tool_1, 1)], World),
    view(World, View),
    solve_placement(View, tool_1, [before_back_wall(tool_1, tube)], pose(_, Y, [])),
    table_pose(pose(_, Y0, _)),
    assertion(close_to(Y0, Y)).

test(learned_placement_literal_is_solved) :-
    world(left, left, [held(tool_1, 1)], World),
    position_goal(tube, [tool_pose(H, K, C, T), attached_end(H, K, back), in_free_space(H, T), touching(K, C, back)],
                  World, position_tool(tool_1, tool_1_hook_1, cube, tube), pose(X, Y, Dropped)),
    assertion(Dropped == []),
    assertion(close_to(0.01, X)),
    assertion(close_to(-0.0225, Y)).

% Two hypotheses, each call with its own: touching the back or the front of the cube.
test(each_goal_uses_its_own_hypothesis) :-
    world(left, left, [held(tool_1, 1)], World),
    Action = position_tool(tool_1, tool_1_hook_1, cube, tube),
    Front = [tool_pose(H, K, C, _), attached_end(H, K, back), touching(K, C, front)],
    position_goal(tube, Front, World, Action, pose(XFront, _, [])),
    goal(World, Action, pose(XBack, _, [])),
    assertion(close_to(-0.07, XFront)),                    % the hook's back face (T x 0.15) on x 0.08
    assertion(close_to(0.01, XBack)).

test(preconditions_false_without_the_tool_in_hand, [true(Pose == no_pose(preconditions_false))]) :-
    world(left, left, [], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube), Pose).

test(wrong_side_hook_fails_the_conditions, [true(Pose == no_pose(preconditions_false))]) :-
    world(left, right, [held(tool_2, 1)], World),
    goal(World, position_tool(tool_2, tool_2_hook_1, cube, tube), Pose).

test(unknown_object, [error(existence_error(object, tool_9))]) :-
    world(left, left, [held(tool_1, 1)], World),
    goal(World, position_tool(tool_9, tool_1_hook_1, cube, tube), _).

test(unknown_tube, [error(existence_error(tube, tube_9))]) :-
    world(left, left, [held(tool_1, 1)], World),
    goal(World, position_tool(tool_1, tool_1_hook_1, cube, tube_9), _).

test(not_a_position_action, [error(domain_error(position_tool_action, pull_cube(tool_1, k, cube, tube)))]) :-
    world(left, left, [held(tool_1, 1)], World),
    goal(World, pull_cube(tool_1, k, cube, tube), _).

:- end_tests(solver).
