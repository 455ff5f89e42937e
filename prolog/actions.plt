/*  Tests of the action models and the replaceable tool-pose hypothesis.
    Run alone: swipl -q -g run_tests -t halt prolog/actions.plt
*/
:- use_module(actions).
:- use_module(world).
:- use_module(library(plunit)).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

restore_default :-
    default_hypothesis(Hypothesis),
    set_tool_pose_hypothesis(Hypothesis).

% The tube, the cube against its left wall, and tool_1 (hook on the left at the back end) placed with
% its hook on the cube's back face, held by the gripper.
positioned_world :-
    replace_objects([tube(tube, box(0.60, -0.12, 0.90, 0.02), box(0.60, -0.11, 0.89, 0.01)),
                     cube(cube, box(0.68, -0.04, 0.73, 0.01)),
                     tool(tool_1, box(0.46, -0.0825, 0.76, -0.0125), box(0.46, -0.0825, 0.76, -0.0625),
                          [box(0.73, -0.0625, 0.76, -0.0125)])],
                    [tool_1]).

:- begin_tests(loaded_hypothesis).

test(default_is_the_papers) :-
    tool_pose_hypothesis(Clause),
    assertion(Clause =@= (tool_pose(H, K, C, T) :- attached_end(H, K, back), in_tube_side(C, T, S),
                                                  attached_side(H, K, S), touching(K, C, back))).

:- end_tests(loaded_hypothesis).

:- begin_tests(action_models, [setup(restore_default)]).

test(find_tool,
     [true(Model =@= [[in_tube(_, _), tool(t), gripper_empty], [above_tool(t)], [above_tool(_)], []])]) :-
    action(find_tool(t), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(grip_tool, [true(Model == [[above_tool(t), gripper_empty], [gripping(t)], [gripper_empty], []])]) :-
    action(grip_tool(t), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(position_tool) :-
    action(position_tool(t, k, c, u), Pre, Add, Del, Constraints),
    assertion(Pre =@= [gripping(t), handle(t, H), hook(t, k), in_tube(c, u),
                       attached_end(H, k, back), in_tube_side(c, u, S), attached_side(H, k, S)]),
    assertion(Add == [touching(k, c, back)]),
    assertion(Del == [away_from(t, c)]),
    Pre = [_, handle(t, Handle)|_],
    assertion(Constraints == [between_walls(t, u), before_back_wall(t, u), beside(Handle, c, u)]).

test(pull_cube) :-
    action(pull_cube(t, k, c, u), Pre, Add, Del, Constraints),
    assertion(Pre =@= [gripping(t), handle(t, H), hook(t, k), in_tube(c, u),
                       attached_end(H, k, back), in_tube_side(c, u, S), attached_side(H, k, S),
                       touching(k, c, back)]),
    assertion(Add == [out_of_tube(c, u)]),
    assertion(Del =@= [in_tube(c, u), in_tube_side(c, u, _), in_tube_depth(c, u, _),
                       in_free_space(_, u)]),
    assertion(Constraints == []).

test(move_tool_away,
     [true(Model =@= [[gripping(t), cube(c)], [away_from(t, c)], [touching(_, c, _)], []])]) :-
    action(move_tool_away(t, c), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(ungrip_tool,
     [true(Model =@= [[gripping(t), cube(C), away_from(t, C)], [gripper_empty], [gripping(t)], []])]) :-
    action(ungrip_tool(t), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(six_actions,
     [true(Names == [find_tool, grip_tool, position_tool, pull_cube, move_tool_away, ungrip_tool])]) :-
    findall(Name, (action(Action, _, _, _, _), functor(Action, Name, _)), Names).

:- end_tests(action_models).

:- begin_tests(tool_pose_hypothesis, [setup(restore_default)]).

test(holds_in_the_world) :-
    positioned_world,
    assertion(tool_pose(tool_1_handle, tool_1_hook_1, cube, tube)).

test(replace_with_clause, [cleanup(restore_default)]) :-
    set_tool_pose_hypothesis((tool_pose(H, K, _, T) :- attached_end(H, K, back), in_free_space(H, T))),
    tool_pose_split(h, k, c, t, Conditions, Placement),
    assertion(Conditions == [attached_end(h, k, back)]),
    assertion(Placement == [in_free_space(h, t)]),
    action(position_tool(tool, k, c, t), Pre, Add, _, _),
    Pre = [gripping(tool), handle(tool, Handle)|_],
    assertion(Add == [in_free_space(Handle, t)]).

test(replace_with_list_changes_pull_cube, [cleanup(restore_default)]) :-
    set_tool_pose_hypothesis([tool_pose(H, K, C, _), attached_side(H, K, left), touching(K, C, front)]),
    action(pull_cube(t, k, c, u), Pre, _, _, _),
    assertion(Pre =@= [gripping(t), handle(t, H2), hook(t, k), in_tube(c, u),
                       attached_side(H2, k, left), touching(k, c, front)]).

test(empty_body, [cleanup(restore_default)]) :-
    set_tool_pose_hypothesis([tool_pose(_, _, _, _)]),
    tool_pose_split(h, k, c, t, Conditions, Placement),
    assertion(Conditions-Placement == []-[]).

test(rejects_non_world_literal, [error(domain_error(world_literal, flies(_)))]) :-
    set_tool_pose_hypothesis([tool_pose(H, _, _, _), flies(H)]).

test(rejected_hypothesis_keeps_the_old_one) :-
    catch(set_tool_pose_hypothesis([tool_pose(H, _, _, _), flies(H)]), _, true),
    tool_pose_split(_, _, _, _, Conditions, _),
    assertion(length(Conditions, 3)).

test(rejects_wrong_head, [error(type_error(tool_pose_head, pose(_)))]) :-
    set_tool_pose_hypothesis((pose(_) :- true)).

test(rejects_non_hypothesis, [error(type_error(tool_pose_hypothesis, 42))]) :-
    set_tool_pose_hypothesis(42).

:- end_tests(tool_pose_hypothesis).
