/*  Tests of the world model on hand-written worlds.
    Run alone: swipl -q -g run_tests -t halt prolog/world.plt

    Scenes are written in the tube's frame U (metres): the tube's mouth at the origin, its axis along x;
    its outer box x 0..0.30, y -0.07..0.07, its free floor x 0..0.29, y -0.06..0.06. The cube (0.05 side)
    sits against the left (y 0.01..0.06) or right inner wall (y -0.06..-0.01), its front face 0.08 behind
    the mouth. The tools lie on the table in front of the tube, their handles 0.30 x 0.02 in T. A scene
    is put into W by a pose X_WU, so the same scene can be tried with the tube at any place and yaw.
*/
:- use_module(world).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

gripper(gripper(0.041666, 0.003)).

tube_object(tube(tube, pose(0.0, 0.0, 0.0), box(0.0, -0.07, 0.30, 0.07), box(0.0, -0.06, 0.29, 0.06))).

cube_at(left, pose(0.105, 0.035, 0.0)).
cube_at(right, pose(0.105, -0.035, 0.0)).
cube_at(deep, pose(0.255, 0.035, 0.0)).
cube_at(outside, pose(-0.075, 0.035, 0.0)).

cube_object(Place, cube(cube, Pose, box(-0.025, -0.025, 0.025, 0.025))) :- cube_at(Place, Pose).

handle_box(box(-0.15, -0.01, 0.15, 0.01)).

% tool_shape(Name, Id, Hooks): the tool set, hooks in T.
tool_shape(hook_left_back, tool_1, [box(0.12, 0.01, 0.15, 0.06)]).      % 0.03 wide, 0.05 long
tool_shape(hook_right_back, tool_2, [box(0.13, -0.07, 0.15, -0.01)]).   % 0.02 wide, 0.06 long
tool_shape(t_back, tool_3, [box(0.12, 0.01, 0.15, 0.06), box(0.12, -0.06, 0.15, -0.01)]).
tool_shape(stick, tool_4, []).
tool_shape(hook_left_front, tool_5, [box(-0.15, 0.01, -0.12, 0.06)]).

% tool_object(+Name, +Pose, -Tool): the tool of that shape with T at Pose.
tool_object(Name, Pose, tool(Id, Pose, Handle, Hooks)) :-
    tool_shape(Name, Id, Hooks),
    handle_box(Handle).

% The tool set on the table, tool_N's T at (-0.03, -0.25 - 0.12 (N - 1)) in U.
table_tools(Tools) :-
    findall(Tool, ( nth1(N, [hook_left_back, hook_right_back, t_back, stick, hook_left_front], Name),
                    Y is -0.25 - 0.12 * (N - 1),
                    tool_object(Name, pose(-0.03, Y, 0.0), Tool) ),
            Tools).

% tool_1 moved into the tube: its hook's front face on the cube's (left) back face.
positioned_tool_1(Tool) :- tool_object(hook_left_back, pose(0.01, -0.0225, 0.0), Tool).

% placed(+X_WU, +Object, -ObjectW): the object of a scene in U, with U at X_WU.
placed(pose(X, Y, Yaw), Object, Placed) :-
    Object =.. [Kind, Id, pose(OX, OY, OYaw)|Boxes],
    WX is X + cos(Yaw) * OX - sin(Yaw) * OY,
    WY is Y + sin(Yaw) * OX + cos(Yaw) * OY,
    WYaw is Yaw + OYaw,
    Placed =.. [Kind, Id, pose(WX, WY, WYaw)|Boxes].

% world_of(+Objects, +Held, -World), world_at(+X_WU, +Objects, +Held, -World): the world of a scene.
world_of(Objects, Held, World) :- world_at(pose(0.60, -0.05, 0.0), Objects, Held, World).
world_at(X_WU, Objects, Held, world(Placed, Held, Gripper)) :-
    maplist(placed(X_WU), Objects, Placed),
    gripper(Gripper).

% scene(+CubePlace, +Held, -World): the tube, the cube at CubePlace and every tool on the table.
scene(CubePlace, Held, World) :-
    scene_objects(CubePlace, Objects),
    world_of(Objects, Held, World).

scene_objects(CubePlace, [Tube, Cube|Tools]) :-
    tube_object(Tube), cube_object(CubePlace, Cube), table_tools(Tools).

positioned_objects([Tube, Cube, Tool]) :-
    tube_object(Tube), cube_object(left, Cube), positioned_tool_1(Tool).

positioned_scene(World) :-
    positioned_objects(Objects),
    world_of(Objects, [held(tool_1, 1)], World).

state(World, State) :- abstract_state(tube, World, State).

% The poses of U in W the rotation tests put the scenes at: 0, 30, -45, 90 and 180 degrees about
% different points.
tube_pose(pose(0.60, -0.05, 0.0)).
tube_pose(pose(0.35, 0.40, Yaw)) :- Yaw is pi / 6.
tube_pose(pose(-0.20, 0.10, Yaw)) :- Yaw is -pi / 4.
tube_pose(pose(0.50, 0.55, Yaw)) :- Yaw is pi / 2.
tube_pose(pose(1.10, -0.30, Yaw)) :- Yaw is pi.

:- begin_tests(world_term).

test(parts_are_named_by_the_world_model) :-
    scene(left, [], World),
    state(World, State),
    forall(member(L, [handle(tool_1, tool_1_grasp_1), hook(tool_3, tool_3_hook_1), hook(tool_3, tool_3_hook_2),
                      part_of(tool_3_hook_2, tool_3), cube(cube), tube(tube), tool(tool_5)]),
           assertion(memberchk(L, State))),
    assertion(\+ memberchk(hook(tool_4, _), State)).

test(malformed_object, [error(type_error(object_term, cube(cube, pose(0, 0, 0), box(1, 0, 0, 1))))]) :-
    gripper(G),
    abstract_state(tube, world([cube(cube, pose(0, 0, 0), box(1, 0, 0, 1))], [], G), _).

test(pose_must_be_numbers, [error(type_error(object_term, _))]) :-
    gripper(G),
    abstract_state(tube, world([cube(cube, pose(0, zero, 0), box(-1, -1, 1, 1))], [], G), _).

test(held_tool_must_be_a_tool, [error(existence_error(tool, tool_9))]) :-
    tube_object(Tube),
    world_of([Tube], [held(tool_9, 1)], World),
    abstract_state(tube, World, _).

test(a_held_tool_is_held_in_a_grasp, [error(type_error(held(tool, grasp), tool_1))]) :-
    scene(left, [tool_1], World),
    abstract_state(tube, World, _).

test(one_held_tool_at_most, [error(domain_error(at_most_one_held_tool, [held(tool_1, 1), held(tool_2, 1)]))]) :-
    scene(left, [held(tool_1, 1), held(tool_2, 1)], World),
    abstract_state(tube, World, _).

test(ids_are_unique, [error(domain_error(unique_object_ids, tube))]) :-
    tube_object(Tube),
    world_of([Tube, Tube], [], World),
    abstract_state(tube, World, _).

test(gripper_is_two_numbers, [error(type_error(gripper(max_opening, margin), gripper(wide)))]) :-
    abstract_state(tube, world([], [], gripper(wide)), _).

test(not_a_world, [error(type_error(world(objects, held_tools, gripper), [tube]))]) :-
    abstract_state(tube, [tube], _).

test(empty_world, [true(State == [gripper_empty])]) :-
    gripper(G),
    abstract_state(tube, world([], [], G), State).

:- end_tests(world_term).

:- begin_tests(cube_and_tube).

test(in_tube) :-
    scene(left, [], World),
    state(World, State),
    assertion(memberchk(in_tube(cube, tube), State)),
    assertion(\+ memberchk(out_of_tube(cube, tube), State)).

test(out_of_tube) :-
    scene(outside, [], World),
    state(World, State),
    assertion(memberchk(out_of_tube(cube, tube), State)),
    assertion(\+ memberchk(in_tube(cube, tube), State)),
    assertion(\+ memberchk(in_tube_side(cube, tube, _), State)).

test(side_left, [nondet, true(Side == left)]) :-
    scene(left, [], World),
    holds(tube, World, in_tube_side(cube, tube, Side)).

test(side_right, [nondet, true(Side == right)]) :-
    scene(right, [], World),
    holds(tube, World, in_tube_side(cube, tube, Side)).

test(depth_shallow, [nondet, true(Depth == shallow)]) :-
    scene(left, [], World),
    holds(tube, World, in_tube_depth(cube, tube, Depth)).

test(depth_deep, [nondet, true(Depth == deep)]) :-
    scene(deep, [], World),
    holds(tube, World, in_tube_depth(cube, tube, Depth)).

test(situation_is_judged_against_the_tube_box) :-
    % a free space that leaves out the cube's strip does not change where the cube is
    cube_object(left, Cube),
    world_of([tube(tube, pose(0.0, 0.0, 0.0), box(0.0, -0.07, 0.30, 0.07), box(0.0, -0.06, 0.29, 0.01)), Cube],
             [], World),
    state(World, State),
    assertion(memberchk(in_tube(cube, tube), State)),
    assertion(memberchk(in_tube_side(cube, tube, left), State)).

:- end_tests(cube_and_tube).

:- begin_tests(structure).

test(attached_end_back) :-
    scene(left, [], World),
    assertion(holds(tube, World, attached_end(tool_1_grasp_1, tool_1_hook_1, back))),
    assertion(\+ holds(tube, World, attached_end(tool_1_grasp_1, tool_1_hook_1, front))).

test(attached_end_front, [nondet, true(End == front)]) :-
    scene(left, [], World),
    holds(tube, World, attached_end(tool_5_grasp_1, tool_5_hook_1, End)).

test(attached_end_middle, [nondet, true(End == middle)]) :-
    handle_box(Handle),
    world_of([tool(tool_1, pose(0.0, -0.3, 0.0), Handle, [box(-0.015, 0.01, 0.015, 0.06)])], [], World),
    holds(tube, World, attached_end(tool_1_grasp_1, tool_1_hook_1, End)).

test(attached_side, [nondet, true(Sides == [left-left, right-right, t1-left, t2-right])]) :-
    scene(left, [], World),
    holds(tube, World, attached_side(tool_1_grasp_1, tool_1_hook_1, S1)),
    holds(tube, World, attached_side(tool_2_grasp_1, tool_2_hook_1, S2)),
    holds(tube, World, attached_side(tool_3_grasp_1, tool_3_hook_1, T1)),
    holds(tube, World, attached_side(tool_3_grasp_1, tool_3_hook_2, T2)),
    Sides = [S1-left, S2-right, t1-T1, t2-T2].

% In grasp 2 the hand takes the handle at the end its hooks are nearer: the hooks are at the other end from
% the hand's, and on the other side.
test(the_other_grasp_turns_ends_and_sides) :-
    scene(left, [], World),
    state(World, S),
    assertion(memberchk(attached_end(tool_1_grasp_2, tool_1_hook_1, front), S)),
    assertion(memberchk(attached_side(tool_1_grasp_2, tool_1_hook_1, right), S)),
    assertion(memberchk(attached_end(tool_5_grasp_2, tool_5_hook_1, back), S)),     % a front hook
    assertion(memberchk(attached_side(tool_5_grasp_2, tool_5_hook_1, right), S)),
    assertion(memberchk(handle(tool_5, tool_5_grasp_2), S)),
    assertion(memberchk(part_of(tool_5_grasp_2, tool_5), S)),
    % what does not depend on the grasp is the same for both
    assertion(memberchk(wider(tool_1_hook_1, tool_1_grasp_2), S)),
    assertion(\+ memberchk(narrower(tool_1_grasp_1, tool_1_grasp_2), S)).

test(a_middle_hook_is_in_the_middle_in_both_grasps) :-
    handle_box(Handle),
    world_of([tool(tool_1, pose(0.0, -0.3, 0.0), Handle, [box(-0.015, 0.01, 0.015, 0.06)])], [], World),
    assertion(holds(tube, World, attached_end(tool_1_grasp_2, tool_1_hook_1, middle))),
    assertion(holds(tube, World, attached_side(tool_1_grasp_2, tool_1_hook_1, right))).

test(grasp_names, [true(Tool-Grasp == tool_12-2)]) :-
    grasp_name(tool_12, 2, Name),
    assertion(Name == tool_12_grasp_2),
    grasp_name(Tool, Grasp, Name).

test(no_hook_no_structure, [fail]) :-
    scene(left, [], World),
    holds(tube, World, attached_end(tool_4_grasp_1, _, _)).

test(widths) :-
    scene(left, [], World),
    state(World, S),
    assertion(memberchk(wider(tool_1_hook_1, tool_1_grasp_1), S)),        % 0.03 against 0.02
    assertion(memberchk(narrower(tool_1_grasp_1, tool_1_hook_1), S)),
    assertion(\+ memberchk(wider(tool_2_hook_1, tool_2_grasp_1), S)),     % 0.02 against 0.02: the same
    assertion(\+ memberchk(narrower(tool_2_hook_1, tool_2_grasp_1), S)),
    assertion(memberchk(narrower(tool_1_grasp_1, tube), S)),              % 0.02 against the free width 0.12
    assertion(\+ memberchk(wider(tool_1_grasp_1, tube), S)),
    assertion(\+ memberchk(narrower(tool_1_grasp_1, tool_2_grasp_1), S)).  % parts of different tools

test(lengths) :-
    scene(left, [], World),
    state(World, S),
    assertion(memberchk(longer(tool_1_grasp_1, tool_1_hook_1), S)),
    assertion(memberchk(shorter(tool_1_hook_1, tool_1_grasp_1), S)),
    assertion(memberchk(longer(tool_1_grasp_1, tube), S)),                % 0.30 against the free length 0.29
    assertion(memberchk(shorter(tool_1_hook_1, tube), S)),
    assertion(\+ memberchk(longer(tool_3_hook_1, tool_3_hook_2), S)).    % both 0.05

test(fits_across) :-
    scene(left, [], World),
    assertion(holds(tube, World, fits_across(tool_1_hook_1, tube))),           % 0.05 + 0.02 against 0.12
    tube_object(Tube), handle_box(Handle),
    world_of([Tube, tool(tool_1, pose(0.0, -0.3, 0.0), Handle, [box(0.12, 0.01, 0.15, 0.11)])], [], Wide),
    assertion(\+ holds(tube, Wide, fits_across(tool_1_hook_1, tube))).         % 0.10 + 0.02: no room

% The fingertips are 0.041666 - 0.003 = 0.038666 apart at most; a handle must be narrower by more than
% the tolerance.
test(graspable_by_the_handle_width) :-
    Widths = [0.02-true, 0.03-true, 0.034-false, 0.045-false],
    forall(member(W-Expected, Widths),
           ( HalfW is W / 2, MinusHalfW is -HalfW,
             world_of([tool(tool_1, pose(0.0, -0.3, 0.0), box(-0.15, MinusHalfW, 0.15, HalfW), [])], [], World),
             state(World, State),
             ( memberchk(graspable(tool_1), State) -> Found = true ; Found = false ),
             assertion(Found-W == Expected-W) )).

test(graspable_by_the_gripper_given) :-
    handle_box(Handle),
    Tool = tool(tool_1, pose(0.0, -0.3, 0.0), Handle, []),
    abstract_state(tube, world([Tool], [], gripper(0.041666, 0.003)), Wide),
    abstract_state(tube, world([Tool], [], gripper(0.02, 0.003)), Narrow),
    assertion(memberchk(graspable(tool_1), Wide)),
    assertion(\+ memberchk(graspable(tool_1), Narrow)).

:- end_tests(structure).

:- begin_tests(spatial).

test(touching_back_when_positioned) :-
    positioned_scene(World),
    state(World, S),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), S)),
    assertion(\+ memberchk(touching(tool_1_hook_1, cube, front), S)),
    assertion(\+ memberchk(touching(tool_1_grasp_1, cube, _), S)).

test(not_touching_on_the_table) :-
    scene(left, [], World),
    state(World, S),
    assertion(\+ memberchk(touching(_, cube, _), S)).

test(not_touching_one_centimetre_behind) :-
    tube_object(Tube), cube_object(left, Cube),
    tool_object(hook_left_back, pose(0.02, -0.0225, 0.0), Tool),
    world_of([Tube, Cube, Tool], [held(tool_1, 1)], World),
    assertion(\+ holds(tube, World, touching(tool_1_hook_1, cube, back))).

test(touching_needs_overlap_across) :-
    tube_object(Tube), cube_object(right, Cube),       % the hook is behind the left half, the cube right
    positioned_tool_1(Tool),
    world_of([Tube, Cube, Tool], [held(tool_1, 1)], World),
    assertion(\+ holds(tube, World, touching(tool_1_hook_1, cube, back))).

test(touching_the_side_faces) :-
    tube_object(Tube), cube_object(left, Cube),
    tool_object(stick, pose(0.105, 0.0, 0.0), Tool),       % the handle's left edge on the cube's right face
    world_of([Tube, Cube, Tool], [], World),
    assertion(holds(tube, World, touching(tool_4_grasp_1, cube, right))).

test(in_free_space) :-
    positioned_scene(World),
    assertion(holds(tube, World, in_free_space(tool_1_grasp_1, tube))),
    assertion(holds(tube, World, in_free_space(tool_1_hook_1, tube))),
    scene(left, [], OnTable),
    assertion(\+ holds(tube, OnTable, in_free_space(tool_1_grasp_1, tube))).

test(away_from) :-
    scene(left, [], World),
    assertion(holds(tube, World, away_from(tool_1, cube))),
    positioned_scene(Positioned),
    assertion(\+ holds(tube, Positioned, away_from(tool_1, cube))).

test(gripping) :-
    scene(left, [held(tool_2, 1)], World),
    state(World, S),
    assertion(memberchk(gripping(tool_2, tool_2_grasp_1), S)),
    assertion(\+ memberchk(gripping(tool_1, _), S)),
    assertion(\+ memberchk(gripper_empty, S)),
    scene(left, [], Empty),
    state(Empty, S0),
    assertion(memberchk(gripper_empty, S0)),
    assertion(\+ memberchk(gripping(_, _), S0)),
    scene(left, [held(tool_2, 2)], InGrasp2),
    state(InGrasp2, S2),
    assertion(memberchk(gripping(tool_2, tool_2_grasp_2), S2)).

:- end_tests(spatial).

:- begin_tests(tube_frame).

% Every relation is the tube's: the same scene, put anywhere at any yaw, has the same abstract state.
test(the_same_state_at_every_pose_of_the_scene) :-
    scene_objects(left, Table), positioned_objects(Positioned), scene_objects(right, Right),
    scene_objects(deep, Deep), scene_objects(outside, Out),
    forall(member(Objects-Held, [Table-[], Positioned-[held(tool_1, 1)], Right-[held(tool_2, 1)], Deep-[], Out-[]]),
           ( findall(State, ( tube_pose(X_WU), world_at(X_WU, Objects, Held, World), state(World, State) ),
                     [First|Others]),
             length(Others, 4),
             forall(member(Other, Others), assertion(Other == First)) )).

test(the_tube_at_90_degrees_keeps_left_and_back) :-
    positioned_objects(Objects),
    world_at(pose(0.50, 0.55, 1.5707963267948966), Objects, [held(tool_1, 1)], World),
    World = world(Placed, _, _),
    memberchk(cube(cube, pose(CX, CY, _), _), Placed),
    assertion(abs(CX - 0.465) < 1.0e-9),               % left of the axis is -x of W, depth along +y
    assertion(abs(CY - 0.655) < 1.0e-9),
    state(World, S),
    assertion(memberchk(in_tube_side(cube, tube, left), S)),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), S)).

% A tool's own structure does not depend on its yaw; where it is, is judged in the tube's frame.
test(a_rotated_tool_keeps_its_hook_end_and_side) :-
    tube_object(Tube), cube_object(left, Cube),
    forall(member(Degrees, [0, 37, 90, -120, 180]),
           ( Yaw is Degrees * pi / 180,
             tool_object(hook_left_back, pose(-0.2, -0.3, Yaw), Tool),
             world_of([Tube, Cube, Tool], [], World),
             state(World, S),
             assertion(memberchk(attached_end(tool_1_grasp_1, tool_1_hook_1, back), S)),
             assertion(memberchk(attached_side(tool_1_grasp_1, tool_1_hook_1, left), S)),
             assertion(memberchk(wider(tool_1_hook_1, tool_1_grasp_1), S)),
             assertion(memberchk(away_from(tool_1, cube), S)) )).

test(a_tool_at_a_right_angle_to_the_tube_is_not_in_it) :-
    tube_object(Tube), cube_object(left, Cube),
    tool_object(stick, pose(0.20, 0.0, 1.5707963267948966), Tool),   % across the tube, over the walls
    world_of([Tube, Cube, Tool], [held(tool_4, 1)], World),
    assertion(\+ holds(tube, World, in_free_space(tool_4_grasp_1, tube))).

:- end_tests(tube_frame).

:- begin_tests(abstract_state).

test(sorted_ground_and_complete) :-
    scene(left, [], World),
    state(World, State),
    assertion(ground(State)),
    assertion(msort(State, State)),
    assertion(sort(State, State)),
    forall(member(L, [in_tube(cube, tube), in_tube_side(cube, tube, left), in_tube_depth(cube, tube, shallow),
                      attached_end(tool_1_grasp_1, tool_1_hook_1, back),
                      attached_side(tool_1_grasp_1, tool_1_hook_1, left), gripper_empty, graspable(tool_1),
                      away_from(tool_1, cube), handle(tool_1, tool_1_grasp_1), tool(tool_4)]),
           assertion(memberchk(L, State))),
    assertion(\+ memberchk(touching(_, _, _), State)),
    forall(member(L, State), assertion(vocabulary:world_literal(L))).

test(positioned_state) :-
    positioned_scene(World),
    state(World, State),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), State)),
    assertion(memberchk(gripping(tool_1, tool_1_grasp_1), State)),
    assertion(memberchk(in_free_space(tool_1_grasp_1, tube), State)).

test(holds) :-
    scene(left, [], World),
    assertion(holds(tube, World, in_tube(cube, tube))),
    assertion(\+ holds(tube, World, out_of_tube(cube, tube))).

test(holds_unknown_object, [error(existence_error(object, cube_9))]) :-
    scene(left, [], World),
    holds(tube, World, in_tube(cube_9, tube)).

test(holds_not_a_literal, [error(domain_error(world_literal, flying(cube)))]) :-
    scene(left, [], World),
    holds(tube, World, flying(cube)).

test(tolerance_is_stated_once, [true(T == 0.005)]) :-
    tolerance(T).

:- end_tests(abstract_state).
