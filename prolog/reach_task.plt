/*  Tests of the reach task's module through the layer that uses it: its situation literals in the world model,
    its action models in the planner, its limits in the solver, its goal and place in the learner.
    Run alone: swipl -q -g run_tests -t halt prolog/reach_task.plt

    Scenes are written in the zone's frame U (metres), put into W by a pose X_WU: the zone 0.14 long (x) and
    0.20 wide at U's origin; the cube (0.05 side) on its axis 0.10 beyond its far edge (its centre at x 0.195);
    the wall (0.08 x 0.03) against the cube's left face (+y), its far end flush with the cube's far face. The
    tools lie nearer the robot, their handles 0.30 x 0.02 in T.
*/
:- use_module(world).
:- use_module(planner).
:- use_module(solver).
:- use_module(learner).
:- use_module(task).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

gripper(gripper(0.041666, 0.003)).

zone_object(zone(zone, pose(0.0, 0.0, 0.0), box(-0.07, -0.10, 0.07, 0.10))).
cube_at(beyond, pose(0.195, 0.0, 0.0)).
cube_at(in_zone, pose(-0.02, -0.01, 0.0)).
cube_at(beside_zone, pose(0.0, 0.30, 0.0)).
wall_object(left, wall(wall, pose(0.18, 0.04, 0.0), box(-0.04, -0.015, 0.04, 0.015))).
wall_object(right, wall(wall, pose(0.18, -0.04, 0.0), box(-0.04, -0.015, 0.04, 0.015))).

cube_object(Place, cube(cube, Pose, box(-0.025, -0.025, 0.025, 0.025))) :- cube_at(Place, Pose).

% tool_1: a hook on the left at the back; tool_2: a hook on the right at the back.
tool_object(tool_1, Pose, tool(tool_1, Pose, box(-0.15, -0.01, 0.15, 0.01), [box(0.12, 0.01, 0.15, 0.06)])).
tool_object(tool_2, Pose, tool(tool_2, Pose, box(-0.15, -0.01, 0.15, 0.01), [box(0.12, -0.06, 0.15, -0.01)])).

table_tools([T1, T2]) :-
    tool_object(tool_1, pose(-0.25, -0.30, 0.0), T1),
    tool_object(tool_2, pose(-0.25, -0.45, 0.0), T2).

% placed(+X_WU, +Object, -ObjectW): the object of a scene in U, with U at X_WU.
placed(pose(X, Y, Yaw), Object, Placed) :-
    Object =.. [Kind, Id, pose(OX, OY, OYaw)|Boxes],
    WX is X + cos(Yaw) * OX - sin(Yaw) * OY,
    WY is Y + sin(Yaw) * OX + cos(Yaw) * OY,
    WYaw is Yaw + OYaw,
    Placed =.. [Kind, Id, pose(WX, WY, WYaw)|Boxes].

% scene(+X_WU, +CubePlace, +WallSide, +Tools, +Held, -World)
scene(X_WU, CubePlace, WallSide, Tools, Held, world(Objects, Held, Gripper)) :-
    zone_object(Zone), cube_object(CubePlace, Cube), wall_object(WallSide, Wall),
    maplist(placed(X_WU), [Zone, Cube, Wall|Tools], Objects),
    gripper(Gripper).

state(CubePlace, WallSide, Tools, Held, State) :-
    scene(pose(0.70, -0.10, 0.26), CubePlace, WallSide, Tools, Held, World),
    abstract_state(reach, World, State).

default_hypothesis(H) :- task_default_hypothesis(reach, H).

:- begin_tests(reach_situation).

test(the_goal_and_the_place) :-
    task_goal(reach, Goal), task_place(reach, Kind),
    assertion(Goal == within_reach(cube, zone)),
    assertion(Kind == zone).

test(out_of_reach_against_the_wall_on_its_side) :-
    table_tools(Tools),
    state(beyond, left, Tools, [], Left),
    assertion(subset([cube(cube), zone(zone), wall(wall), out_of_reach(cube, zone), against_wall(cube, left)], Left)),
    assertion(\+ memberchk(within_reach(cube, zone), Left)),
    state(beyond, right, Tools, [], Right),
    assertion(memberchk(against_wall(cube, right), Right)),
    assertion(\+ memberchk(against_wall(cube, left), Right)).

test(within_reach_in_the_zone) :-
    table_tools(Tools),
    state(in_zone, left, Tools, [], State),
    assertion(memberchk(within_reach(cube, zone), State)),
    assertion(\+ memberchk(out_of_reach(cube, zone), State)),
    assertion(\+ memberchk(against_wall(cube, _), State)).

test(neither_beside_the_zone) :-
    table_tools(Tools),
    state(beside_zone, left, Tools, [], State),
    assertion(\+ memberchk(within_reach(cube, zone), State)),
    assertion(\+ memberchk(out_of_reach(cube, zone), State)).

test(no_tube_literal_in_the_reach_task) :-
    table_tools(Tools),
    state(beyond, left, Tools, [], State),
    forall(member(L, State), \+ functor(L, in_tube, _)),
    forall(member(L, State), \+ functor(L, fits_across, _)).

test(an_unknown_task_is_named, [error(domain_error(task, sweep))]) :-
    table_tools(Tools),
    scene(pose(0.0, 0.0, 0.0), beyond, left, Tools, [], World),
    abstract_state(sweep, World, _).

:- end_tests(reach_situation).

:- begin_tests(reach_actions).

test(the_plan_of_table_1_with_the_reach_task) :-
    table_tools(Tools),
    state(beyond, left, Tools, [], State),
    default_hypothesis(H),
    plan(reach, H, State, within_reach(cube, zone), Result),
    assertion(Result == plan([find_tool(tool_1, tool_1_grasp_1), grip_tool(tool_1, tool_1_grasp_1),
                              position_tool(tool_1, tool_1_hook_1, cube, zone),
                              pull_cube(tool_1, tool_1_hook_1, cube, zone),
                              move_tool_away(tool_1, cube), ungrip_tool(tool_1)])).

test(the_wall_on_the_right_asks_for_the_right_hook) :-
    table_tools(Tools),
    state(beyond, right, Tools, [], State),
    default_hypothesis(H),
    plan(reach, H, State, within_reach(cube, zone), plan([find_tool(Tool, _)|_])),
    assertion(Tool == tool_2).

test(nothing_out_of_reach, [true(Result == no_plan(nothing_out_of_reach))]) :-
    table_tools(Tools),
    state(in_zone, left, Tools, [], State0),
    exclude(==(within_reach(cube, zone)), State0, State),
    default_hypothesis(H),
    plan(reach, H, State, within_reach(cube, zone), Result).

test(the_pose_puts_the_hook_behind_the_cube_and_the_handle_on_the_open_side) :-
    tool_object(tool_1, pose(0.0, -0.30, 0.0), Tool),
    scene(pose(0.0, 0.0, 0.0), beyond, left, [Tool], [held(tool_1, 1)], World),
    default_hypothesis(H),
    position_goal(reach, H, World, position_tool(tool_1, tool_1_hook_1, cube, zone), pose(X, Y, Dropped)),
    assertion(Dropped == []),
    assertion(abs(X - (0.22 - 0.12)) < 1.0e-6),      % the hook's front face on the cube's far face
    assertion(Y + 0.01 =< -0.025 + 1.0e-9).          % the handle clear of the cube, on its right

:- end_tests(reach_actions).

:- begin_tests(reach_learning).

% The teacher's demonstration with tool_1: gripped, placed behind the cube, the cube dragged into the zone with
% it, the tool put down.
demonstration([S0, S1, S2, S3, S4]) :-
    table_tools([T1, T2]),
    state(beyond, left, [T1, T2], [], S0),
    state(beyond, left, [T1, T2], [held(tool_1, 1)], S1),
    tool_object(tool_1, pose(0.10, -0.0575, 0.0), Placed),
    state(beyond, left, [Placed, T2], [held(tool_1, 1)], S2),
    tool_object(tool_1, pose(-0.12, -0.0575, 0.0), Pulled),
    cube_pulled(Pulled, T2, S3),
    tool_object(tool_1, pose(-0.25, -0.30, 0.0), Back),
    cube_pulled(Back, T2, S4).

cube_pulled(Tool, Other, State) :-
    zone_object(Zone), wall_object(left, Wall), gripper(G),
    Cube = cube(cube, pose(-0.025, 0.0, 0.0), box(-0.025, -0.025, 0.025, 0.025)),
    maplist(placed(pose(0.70, -0.10, 0.26)), [Zone, Cube, Wall, Tool, Other], Objects),
    abstract_state(reach, world(Objects, [held(tool_1, 1)], G), State).

test(the_drag_is_the_new_action) :-
    demonstration(Trace),
    tool_action_model(reach, Trace, action(tool_action, Pre, Add, Delete)),
    assertion(memberchk(within_reach(cube, zone), Add)),
    assertion(memberchk(out_of_reach(cube, zone), Delete)),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), Pre)).

test(the_example_is_about_the_zone_and_the_wall_side) :-
    demonstration(Trace),
    tool_action_model(reach, Trace, action(tool_action, Pre, _, _)),
    example(reach, Pre, tool_1, tool_1_grasp_1, tool_1_hook_1, clause(Head, Body, Types), true),
    assertion(Head == tool_pose(tool_1_grasp_1, tool_1_hook_1, cube, zone)),
    assertion(subset([against_wall(cube, left), attached_side(tool_1_grasp_1, tool_1_hook_1, left),
                      attached_end(tool_1_grasp_1, tool_1_hook_1, back), touching(tool_1_hook_1, cube, back),
                      out_of_reach(cube, zone)], Body)),
    assertion(memberchk(zone-zone, Types)),
    assertion(\+ ( member(L, Body), arg(_, L, wall) )).

test(the_tube_task_sees_no_new_action_in_the_drag, [fail]) :-
    demonstration(Trace),
    tool_action_model(tube, Trace, _).

:- end_tests(reach_learning).
