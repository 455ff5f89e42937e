/*  Tests of the planner on hand-written abstract states.
    Run alone: swipl -q -g run_tests -t halt prolog/planner.plt
*/
:- use_module(planner).
:- use_module(actions).
:- use_module(library(plunit)).
:- use_module(library(lists)).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

% plan(+State, +Goal, -Result), planned_effects(+State, +Plan, -Effects): the tube task's, with the default
% hypothesis; plan(+Hypothesis, +State, +Goal, -Result) with another.
plan(State, Goal, Result) :-
    default_hypothesis(Hypothesis),
    plan(Hypothesis, State, Goal, Result).
plan(Hypothesis, State, Goal, Result) :-
    plan(tube, Hypothesis, State, Goal, Result).
planned_effects(State, Plan, Effects) :-
    default_hypothesis(Hypothesis),
    planned_effects(tube, Hypothesis, State, Plan, Effects).

% The cube in the tube against its left wall; tool_1 is a straight stick, tool_2 has a hook on the
% left at the back end in grasp 1 (at the front, on the other side, in grasp 2); both lie on the table.
scene_literals([cube(cube), tube(tube), in_tube(cube, tube), in_tube_side(cube, tube, left),
                in_tube_depth(cube, tube, shallow)]).
stick_literals([tool(tool_1), part_of(tool_1_grasp_1, tool_1), handle(tool_1, tool_1_grasp_1),
                part_of(tool_1_grasp_2, tool_1), handle(tool_1, tool_1_grasp_2),
                away_from(tool_1, cube), graspable(tool_1)]).
hook_tool_literals(Side,
               [tool(tool_2), part_of(tool_2_grasp_1, tool_2), part_of(tool_2_grasp_2, tool_2),
                part_of(tool_2_hook_1, tool_2), handle(tool_2, tool_2_grasp_1), handle(tool_2, tool_2_grasp_2),
                hook(tool_2, tool_2_hook_1), graspable(tool_2),
                attached_end(tool_2_grasp_1, tool_2_hook_1, back), attached_end(tool_2_grasp_2, tool_2_hook_1, front),
                attached_side(tool_2_grasp_1, tool_2_hook_1, Side), attached_side(tool_2_grasp_2, tool_2_hook_1, Other),
                away_from(tool_2, cube)]) :-
    other_side(Side, Other).

other_side(left, right).
other_side(right, left).

start_state(HookSide, State) :-
    scene_literals(Scene), stick_literals(Stick), hook_tool_literals(HookSide, Hook),
    append([Scene, Stick, Hook, [gripper_empty]], State).

table_1([find_tool(tool_2, tool_2_grasp_1), grip_tool(tool_2, tool_2_grasp_1),
         position_tool(tool_2, tool_2_hook_1, cube, tube), pull_cube(tool_2, tool_2_hook_1, cube, tube),
         move_tool_away(tool_2, cube), ungrip_tool(tool_2)]).

:- begin_tests(planner).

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
    plan([gripping(tool_2, tool_2_grasp_1)|State1], out_of_tube(cube, tube), Result).

% Held in the grasp that puts its hook at the front, the tool (apart from the cube) is put down and taken by
% its other end.
test(held_in_the_wrong_grasp_take_it_again, [true(Result == plan([ungrip_tool(tool_2)|Plan]))]) :-
    start_state(left, State0),
    selectchk(gripper_empty, State0, State1),
    table_1(Plan),
    plan([gripping(tool_2, tool_2_grasp_2)|State1], out_of_tube(cube, tube), Result).

test(a_hook_at_the_front_is_used_by_the_other_grasp,
     [true(Result = plan([find_tool(tool_2, tool_2_grasp_2), grip_tool(tool_2, tool_2_grasp_2)|_]))]) :-
    start_state(right, State),
    plan(State, out_of_tube(cube, tube), Result0),
    assertion(Result0 == no_plan(no_tool_satisfies(tool_pose))),
    % tool_2 with its hook at the front on the right: held by its other end, the hook is at the back, left
    maplist(turned_hook, State, Turned),
    plan(Turned, out_of_tube(cube, tube), Result).

turned_hook(attached_end(H, K, back), attached_end(H, K, front)) :- !.
turned_hook(attached_end(H, K, front), attached_end(H, K, back)) :- !.
turned_hook(L, L).

test(after_pulling_put_the_tool_down,
     [true(Result == plan([move_tool_away(tool_2, cube), ungrip_tool(tool_2)]))]) :-
    plan([cube(cube), tube(tube), tool(tool_2), gripping(tool_2, tool_2_grasp_1), out_of_tube(cube, tube),
          touching(tool_2_hook_1, cube, back)],
         out_of_tube(cube, tube), Result).

test(hypothesis_decides_the_tool, [true(Result = plan([find_tool(tool_2, tool_2_grasp_1)|_]))]) :-
    start_state(right, State),
    plan([tool_pose(H, K, C, _), attached_side(H, K, right), touching(K, C, back)], State,
         out_of_tube(cube, tube), Result).

% Two hypotheses in turn, each call with its own: neither leaves anything behind for the other.
test(each_plan_uses_its_own_hypothesis) :-
    start_state(right, State),
    Right = [tool_pose(H, K, C, _), attached_side(H, K, right), touching(K, C, back)],
    plan(Right, State, out_of_tube(cube, tube), RightResult),
    plan(State, out_of_tube(cube, tube), DefaultResult),
    plan(Right, State, out_of_tube(cube, tube), RightAgain),
    assertion(RightResult = plan([find_tool(tool_2, tool_2_grasp_1)|_])),
    assertion(DefaultResult == no_plan(no_tool_satisfies(tool_pose))),
    assertion(RightAgain == RightResult).

% A tool too wide for the gripper is never planned with, and the reason names it.
test(a_tool_too_wide_to_grip_is_not_planned_with, [true(Result == no_plan(not_graspable([tool_2])))]) :-
    start_state(left, State0),
    selectchk(graspable(tool_2), State0, State),
    plan(State, out_of_tube(cube, tube), Result).

test(a_held_tool_needs_no_grip, [true(Result = plan([position_tool(tool_2, tool_2_hook_1, cube, tube)|_]))]) :-
    start_state(left, State0),
    subtract(State0, [graspable(tool_2), gripper_empty], State1),
    plan([gripping(tool_2, tool_2_grasp_1)|State1], out_of_tube(cube, tube), Result).

% tool_3, a copy of tool_2 that the gripper can hold, is used when tool_2 (first otherwise) is too wide.
test(the_other_tool_is_gripped_when_the_first_cannot_be) :-
    start_state(left, State0),
    hook_tool_literals(left, Hook2),
    maplist(renamed_tool, Hook2, Hook3),
    append(State0, Hook3, State),
    plan(State, out_of_tube(cube, tube), First),
    assertion(First = plan([find_tool(tool_2, tool_2_grasp_1)|_])),
    selectchk(graspable(tool_2), State, Wide2),
    plan(Wide2, out_of_tube(cube, tube), Result),
    assertion(Result = plan([find_tool(tool_3, tool_3_grasp_1), grip_tool(tool_3, tool_3_grasp_1)|_])).

renamed_tool(Literal, Renamed) :-
    Literal =.. [Name|Args],
    maplist(renamed_atom, Args, Args3),
    Renamed =.. [Name|Args3].
renamed_atom(A, B) :- atom(A), sub_atom(A, 0, _, After, tool_2), !, sub_atom(A, _, After, 0, Rest),
    atom_concat(tool_3, Rest, B).
renamed_atom(A, A).

test(a_malformed_hypothesis_is_an_error, [error(type_error(tool_pose_hypothesis, 42))]) :-
    start_state(left, State),
    plan(42, State, out_of_tube(cube, tube), _).

% The search carries the type and structure literals aside: no action of Table 1 adds or deletes one.
test(actions_change_no_static_literal) :-
    default_hypothesis(Hyp),
    forall(( action(tube, Hyp, position_tool(t, k, c, u), _, Add, Del, _)
           ; action(tube, Hyp, pull_cube(t, k, c, u), _, Add, Del, _)
           ; member(A, [find_tool(t, h), grip_tool(t, h), move_tool_away(t, c), ungrip_tool(t)]),
             action(tube, Hyp, A, _, Add, Del, _) ),
           forall(( member(L, Add) ; member(L, Del) ),
                  assertion(\+ ( vocabulary:literal_kind(L, Kind), memberchk(Kind, [type, structure]) )))).

test(planned_effects, [true(Effects == [[above_tool(tool_2, tool_2_grasp_1)], [gripping(tool_2, tool_2_grasp_1)],
                                         [touching(tool_2_hook_1, cube, back)], [out_of_tube(cube, tube)],
                                         [away_from(tool_2, cube)], [gripper_empty]])]) :-
    start_state(left, State),
    table_1(Plan),
    planned_effects(State, Plan, Effects).

test(planned_effects_of_an_inapplicable_action,
     [error(domain_error(applicable_action, grip_tool(tool_2, tool_2_grasp_1)))]) :-
    start_state(left, State),
    planned_effects(State, [grip_tool(tool_2, tool_2_grasp_1)], _).

test(goal_names_unknown_object,
     [error(existence_error(object, cube_9, goal(out_of_tube(cube_9, tube))))]) :-
    start_state(left, State),
    plan(State, out_of_tube(cube_9, tube), _).

test(goal_must_be_ground, [error(instantiation_error)]) :-
    start_state(left, State),
    plan(State, out_of_tube(_, tube), _).

:- end_tests(planner).
