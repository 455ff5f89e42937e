/*  Tests of the planner on hand-written abstract states.
    Run alone: swipl -q -g run_tests -t halt prolog/planner.plt
*/
:- use_module(planner).
:- use_module(actions).
:- use_module(library(plunit)).
:- use_module(library(lists)).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

restore_default :-
    default_hypothesis(Hypothesis),
    set_tool_pose_hypothesis(Hypothesis).

% The cube in the tube against its left wall; tool_1 is a straight stick, tool_2 has a hook on the
% left at the back end; both lie on the table.
scene_literals([cube(cube), tube(tube), in_tube(cube, tube), in_tube_side(cube, tube, left),
                in_tube_depth(cube, tube, shallow)]).
stick_literals([tool(tool_1), part_of(tool_1_handle, tool_1), handle(tool_1, tool_1_handle),
                away_from(tool_1, cube)]).
hook_tool_literals(Side,
               [tool(tool_2), part_of(tool_2_handle, tool_2), part_of(tool_2_hook_1, tool_2),
                handle(tool_2, tool_2_handle), hook(tool_2, tool_2_hook_1),
                attached_end(tool_2_handle, tool_2_hook_1, back),
                attached_side(tool_2_handle, tool_2_hook_1, Side), away_from(tool_2, cube)]).

start_state(HookSide, State) :-
    scene_literals(Scene), stick_literals(Stick), hook_tool_literals(HookSide, Hook),
    append([Scene, Stick, Hook, [gripper_empty]], State).

table_1([find_tool(tool_2), grip_tool(tool_2), position_tool(tool_2, tool_2_hook_1, cube, tube),
         pull_cube(tool_2, tool_2_hook_1, cube, tube), move_tool_away(tool_2, cube), ungrip_tool(tool_2)]).

:- begin_tests(planner, [setup(restore_default)]).

test(table_1, [true(Result == plan(Plan))]) :-
    start_state(left, State),
    table_1(Plan),
    plan(State, out_of_tube(cube, tube), Result).

test(goal_as_list, [true(Result == plan(Plan))]) :-
    start_state(left, State),
    table_1(Plan),
    plan(State, [out_of_tube(cube, tube)], Result).

test(no_tool, [true(Result == no_plan(no_tool))]) :-
    scene_literals(Scene),
    plan([gripper_empty|Scene], out_of_tube(cube, tube), Result).

test(wrong_side_hook_satisfies_no_tool_pose, [true(Result == no_plan(no_tool_satisfies(tool_pose)))]) :-
    start_state(right, State),
    plan(State, out_of_tube(cube, tube), Result).

test(nothing_in_tube, [true(Result == no_plan(nothing_in_tube))]) :-
    start_state(left, State0),
    scene_literals([_, _|InTube]),
    subtract(State0, InTube, State),
    plan(State, out_of_tube(cube, tube), Result).

test(goal_already_holds, [true(Result == plan([]))]) :-
    plan([cube(cube), tube(tube), out_of_tube(cube, tube), gripper_empty], out_of_tube(cube, tube), Result).

test(replan_while_gripping, [true(Result == plan(Rest))]) :-
    start_state(left, State0),
    selectchk(gripper_empty, State0, State1),
    table_1([_, _|Rest]),
    plan([gripping(tool_2)|State1], out_of_tube(cube, tube), Result).

test(after_pulling_put_the_tool_down,
     [true(Result == plan([move_tool_away(tool_2, cube), ungrip_tool(tool_2)]))]) :-
    plan([cube(cube), tube(tube), tool(tool_2), gripping(tool_2), out_of_tube(cube, tube),
          touching(tool_2_hook_1, cube, back)],
         out_of_tube(cube, tube), Result).

test(hypothesis_decides_the_tool, [true(Result = plan([find_tool(tool_2)|_])), cleanup(restore_default)]) :-
    set_tool_pose_hypothesis([tool_pose(H, K, C, _), attached_side(H, K, right), touching(K, C, back)]),
    start_state(right, State),
    plan(State, out_of_tube(cube, tube), Result).

test(planned_effects, [true(Effects == [[above_tool(tool_2)], [gripping(tool_2)],
                                         [touching(tool_2_hook_1, cube, back)], [out_of_tube(cube, tube)],
                                         [away_from(tool_2, cube)], [gripper_empty]])]) :-
    start_state(left, State),
    table_1(Plan),
    planned_effects(State, Plan, Effects).

test(planned_effects_of_an_inapplicable_action,
     [error(domain_error(applicable_action, grip_tool(tool_2)))]) :-
    start_state(left, State),
    planned_effects(State, [grip_tool(tool_2)], _).

test(goal_names_unknown_object,
     [error(existence_error(object, cube_9, goal(out_of_tube(cube_9, tube))))]) :-
    start_state(left, State),
    plan(State, out_of_tube(cube_9, tube), _).

test(goal_must_be_ground, [error(instantiation_error)]) :-
    start_state(left, State),
    plan(State, out_of_tube(_, tube), _).

:- end_tests(planner).
