/*  Tests of the world model on hand-written primitive states.
    Run alone: swipl -q -g run_tests -t halt prolog/world.plt

    Geometry (metres, W): the tube's outer box is x 0.60..0.90, y -0.12..0.02; its free floor is
    x 0.60..0.89, y -0.11..0.01. The cube (0.05 side) sits against the left or right inner wall,
    0.08 behind the mouth. The tools lie on the table, handles 0.30 x 0.02 along x.
*/
:- use_module(world).
:- use_module(library(plunit)).
:- use_module(library(lists)).

tube_object(tube(tube, box(0.60, -0.12, 0.90, 0.02), box(0.60, -0.11, 0.89, 0.01))).

cube_object(left, cube(cube, box(0.68, -0.04, 0.73, 0.01))).
cube_object(right, cube(cube, box(0.68, -0.11, 0.73, -0.06))).
cube_object(deep, cube(cube, box(0.83, -0.04, 0.88, 0.01))).
cube_object(outside, cube(cube, box(0.50, -0.04, 0.55, 0.01))).

% The tool set, lying on the table.
tool_object(hook_left_back,                       % tool_1: hook on the left at the back end
    tool(tool_1, box(0.42, -0.30, 0.72, -0.23), box(0.42, -0.30, 0.72, -0.28),
         [box(0.69, -0.28, 0.72, -0.23)])).
tool_object(hook_right_back,                      % tool_2: hook on the right at the back end
    tool(tool_2, box(0.42, -0.40, 0.72, -0.32), box(0.42, -0.34, 0.72, -0.32),
         [box(0.70, -0.40, 0.72, -0.34)])).
tool_object(t_back,                               % tool_3: hooks on both sides at the back end
    tool(tool_3, box(0.42, -0.52, 0.72, -0.40), box(0.42, -0.47, 0.72, -0.45),
         [box(0.69, -0.45, 0.72, -0.40), box(0.69, -0.52, 0.72, -0.47)])).
tool_object(stick,                                % tool_4: a straight stick
    tool(tool_4, box(0.42, -0.56, 0.72, -0.54), box(0.42, -0.56, 0.72, -0.54), [])).
tool_object(hook_left_front,                      % tool_5: hook on the left at the front end
    tool(tool_5, box(0.42, -0.66, 0.72, -0.59), box(0.42, -0.66, 0.72, -0.64),
         [box(0.42, -0.64, 0.45, -0.59)])).

% tool_1 moved into the tube: its hook's front face on the cube's (left) back face.
positioned_tool_1(
    tool(tool_1, box(0.46, -0.0825, 0.76, -0.0125), box(0.46, -0.0825, 0.76, -0.0625),
         [box(0.73, -0.0625, 0.76, -0.0125)])).

all_tools(Tools) :- findall(T, tool_object(_, T), Tools).

% scene(+CubePlace, +Held): the tube, the cube at CubePlace and every tool on the table.
scene(CubePlace, Held) :-
    tube_object(Tube), cube_object(CubePlace, Cube), all_tools(Tools),
    replace_objects([Tube, Cube|Tools], Held).

positioned_scene :-
    tube_object(Tube), cube_object(left, Cube), positioned_tool_1(Tool),
    replace_objects([Tube, Cube, Tool], [tool_1]).

:- begin_tests(world_facts).

test(parts_are_named_by_the_world_model) :-
    scene(left, []),
    assertion(handle(tool_1, tool_1_handle)),
    assertion(hook(tool_3, tool_3_hook_1)),
    assertion(hook(tool_3, tool_3_hook_2)),
    assertion(part_of(tool_3_hook_2, tool_3)),
    assertion(\+ hook(tool_4, _)),
    assertion(cube(cube)), assertion(tube(tube)), assertion(tool(tool_5)).

test(replace_is_whole) :-
    scene(left, []),
    tube_object(Tube), cube_object(left, Cube),
    replace_objects([Tube, Cube], []),
    assertion(\+ tool(_)),
    assertion(\+ box(tool_1_handle, _, _, _, _)).

test(malformed_object_keeps_previous_world, [error(type_error(object_term, cube(cube, box(1, 0, 0, 1))))]) :-
    scene(left, []),
    catch(replace_objects([cube(cube, box(1, 0, 0, 1))], []), E, (assertion(tool(tool_1)), throw(E))).

test(held_tool_must_be_a_tool, [error(existence_error(tool, tool_9))]) :-
    tube_object(Tube),
    replace_objects([Tube], [tool_9]).

:- end_tests(world_facts).

:- begin_tests(cube_and_tube).

test(in_tube) :-
    scene(left, []),
    assertion(in_tube(cube, tube)),
    assertion(\+ out_of_tube(cube, tube)).

test(out_of_tube) :-
    scene(outside, []),
    assertion(out_of_tube(cube, tube)),
    assertion(\+ in_tube(cube, tube)),
    assertion(\+ in_tube_side(cube, tube, _)).

test(side_left, [true(Side == left)]) :-
    scene(left, []),
    in_tube_side(cube, tube, Side).

test(side_right, [true(Side == right)]) :-
    scene(right, []),
    in_tube_side(cube, tube, Side).

test(depth_shallow_with_number, [true(Quality-Depth =@= shallow-0.08)]) :-
    scene(left, []),
    in_tube_depth(cube, tube, Quality),
    depth_in_tube(cube, tube, Depth0),
    Depth is round(Depth0 * 1000) / 1000.

test(depth_deep, [true(Quality == deep)]) :-
    scene(deep, []),
    in_tube_depth(cube, tube, Quality).

test(situation_is_judged_against_the_tube_box) :-
    % a free space that leaves out the cube's strip does not change where the cube is
    cube_object(left, Cube),
    replace_objects([tube(tube, box(0.60, -0.12, 0.90, 0.02), box(0.60, -0.11, 0.89, -0.04)), Cube], []),
    assertion(in_tube(cube, tube)),
    assertion(in_tube_side(cube, tube, left)).

:- end_tests(cube_and_tube).

:- begin_tests(structure).

test(attached_end_back) :-
    scene(left, []),
    assertion(attached_end(tool_1_handle, tool_1_hook_1, back)),
    assertion(\+ attached_end(tool_1_handle, tool_1_hook_1, front)).

test(attached_end_front, [true(End == front)]) :-
    scene(left, []),
    attached_end(tool_5_handle, tool_5_hook_1, End).

test(attached_end_middle, [true(End == middle)]) :-
    replace_objects([tool(tool_1, box(0.42, -0.30, 0.72, -0.23), box(0.42, -0.30, 0.72, -0.28),
                          [box(0.55, -0.28, 0.58, -0.23)])], []),
    attached_end(tool_1_handle, tool_1_hook_1, End).

test(attached_side, [true(Sides == [left-left, right-right, t1-left, t2-right])]) :-
    scene(left, []),
    attached_side(tool_1_handle, tool_1_hook_1, S1),
    attached_side(tool_2_handle, tool_2_hook_1, S2),
    attached_side(tool_3_handle, tool_3_hook_1, T1),
    attached_side(tool_3_handle, tool_3_hook_2, T2),
    Sides = [S1-left, S2-right, t1-T1, t2-T2].

test(no_hook_no_structure, [fail]) :-
    scene(left, []),
    attached_end(tool_4_handle, _, _).

test(widths) :-
    scene(left, []),
    assertion(wider(tool_1_hook_1, tool_1_handle)),        % 0.03 against 0.02
    assertion(narrower(tool_1_handle, tool_1_hook_1)),
    assertion(\+ wider(tool_2_hook_1, tool_2_handle)),     % 0.02 against 0.02: the same
    assertion(\+ narrower(tool_2_hook_1, tool_2_handle)),
    assertion(narrower(tool_1_handle, tube)),              % 0.02 against the free width 0.12
    assertion(\+ wider(tool_1_handle, tube)),
    assertion(\+ narrower(tool_1_handle, tool_2_handle)).  % parts of different tools are not compared

test(lengths) :-
    scene(left, []),
    assertion(longer(tool_1_handle, tool_1_hook_1)),
    assertion(shorter(tool_1_hook_1, tool_1_handle)),
    assertion(longer(tool_1_handle, tube)),                % 0.30 against the free length 0.29
    assertion(shorter(tool_1_hook_1, tube)),
    assertion(\+ longer(tool_3_hook_1, tool_3_hook_2)).    % both 0.05

test(fits_across) :-
    scene(left, []),
    assertion(fits_across(tool_1_hook_1, tube)),           % 0.05 + 0.02 against 0.12
    tube_object(Tube),
    replace_objects([Tube, tool(tool_1, box(0.42, -0.30, 0.72, -0.18), box(0.42, -0.30, 0.72, -0.28),
                                [box(0.69, -0.28, 0.72, -0.18)])], []),
    assertion(\+ fits_across(tool_1_hook_1, tube)).        % 0.10 + 0.02 against 0.12: no room

:- end_tests(structure).

:- begin_tests(spatial).

test(touching_back_when_positioned) :-
    positioned_scene,
    assertion(touching(tool_1_hook_1, cube, back)),
    assertion(\+ touching(tool_1_hook_1, cube, front)),
    assertion(\+ touching(tool_1_handle, cube, _)).

test(not_touching_on_the_table) :-
    scene(left, []),
    assertion(\+ touching(_, cube, _)).

test(not_touching_one_centimetre_behind) :-
    tube_object(Tube), cube_object(left, Cube),
    replace_objects([Tube, Cube,
                     tool(tool_1, box(0.47, -0.0825, 0.77, -0.0125), box(0.47, -0.0825, 0.77, -0.0625),
                          [box(0.74, -0.0625, 0.77, -0.0125)])], [tool_1]),
    assertion(\+ touching(tool_1_hook_1, cube, back)).

test(touching_needs_overlap_across) :-
    tube_object(Tube), cube_object(right, Cube),       % the hook is behind the left half, the cube right
    positioned_tool_1(Tool),
    replace_objects([Tube, Cube, Tool], [tool_1]),
    assertion(\+ touching(tool_1_hook_1, cube, back)).

test(in_free_space) :-
    positioned_scene,
    assertion(in_free_space(tool_1_handle, tube)),
    assertion(in_free_space(tool_1_hook_1, tube)),
    scene(left, []),
    assertion(\+ in_free_space(tool_1_handle, tube)).

test(away_from) :-
    scene(left, []),
    assertion(away_from(tool_1, cube)),
    positioned_scene,
    assertion(\+ away_from(tool_1, cube)).

test(gripping) :-
    scene(left, [tool_2]),
    assertion(gripping(tool_2)),
    assertion(\+ gripping(tool_1)),
    assertion(\+ gripper_empty),
    scene(left, []),
    assertion(gripper_empty),
    assertion(\+ gripping(_)).

:- end_tests(spatial).

:- begin_tests(abstract_state).

test(sorted_ground_and_complete) :-
    scene(left, []),
    abstract_state(State),
    assertion(ground(State)),
    assertion(msort(State, State)),
    assertion(sort(State, State)),
    forall(member(L, [in_tube(cube, tube), in_tube_side(cube, tube, left), in_tube_depth(cube, tube, shallow),
                      attached_end(tool_1_handle, tool_1_hook_1, back),
                      attached_side(tool_1_handle, tool_1_hook_1, left), gripper_empty,
                      away_from(tool_1, cube), handle(tool_1, tool_1_handle), tool(tool_4)]),
           assertion(memberchk(L, State))),
    assertion(\+ memberchk(touching(_, _, _), State)),
    assertion(\+ memberchk(depth_in_tube(_, _, _), State)).

test(positioned_state) :-
    positioned_scene,
    abstract_state(State),
    assertion(memberchk(touching(tool_1_hook_1, cube, back), State)),
    assertion(memberchk(gripping(tool_1), State)),
    assertion(memberchk(in_free_space(tool_1_handle, tube), State)).

test(holds) :-
    scene(left, []),
    assertion(holds(in_tube(cube, tube))),
    assertion(\+ holds(out_of_tube(cube, tube))).

test(holds_unknown_object, [error(existence_error(object, cube_9))]) :-
    scene(left, []),
    holds(in_tube(cube_9, tube)).

test(holds_not_a_literal, [error(domain_error(world_literal, flying(cube)))]) :-
    scene(left, []),
    holds(flying(cube)).

:- end_tests(abstract_state).
