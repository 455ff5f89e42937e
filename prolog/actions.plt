/*  Tests of the action models and the tool-pose hypothesis they take.
    Run alone: swipl -q -g run_tests -t halt prolog/actions.plt
*/
:- use_module(actions).
:- use_module(world).
:- use_module(library(plunit)).
:- use_module(library(lists)).

default_hypothesis([tool_pose(H, K, C, T), attached_end(H, K, back), in_tube_side(C, T, S),
                    attached_side(H, K, S), touching(K, C, back)]).

% The tube, the cube against its left wall, and tool_1 (hook on the left at the back end) placed with
% its hook on the cube's back face, held by the gripper in grasp 1; in the tube's frame, the tube at the origin.
positioned_state(State) :-
    abstract_state(tube, world([tube(tube, pose(0.0, 0.0, 0.0), box(0.0, -0.07, 0.30, 0.07), box(0.0, -0.06, 0.29, 0.06)),
                          cube(cube, pose(0.105, 0.035, 0.0), box(-0.025, -0.025, 0.025, 0.025)),
                          tool(tool_1, pose(0.01, -0.0225, 0.0), box(-0.15, -0.01, 0.15, 0.01),
                               [box(0.12, 0.01, 0.15, 0.06)])],
                         [held(tool_1, 1)], gripper(0.041666, 0.003)),
                   State).

% holds_in(+State, +Hypothesis, ?Handle, ?Hook, ?Cube, ?Tube): the whole hypothesis holds in State.
holds_in(State, Hypothesis, Handle, Hook, Cube, Tube) :-
    tool_pose_split(Hypothesis, Handle, Hook, Cube, Tube, Conditions, Placement),
    append(Conditions, Placement, Body),
    forall(member(L, Body), memberchk(L, State)).

:- begin_tests(default_hypothesis).

test(default_is_the_papers) :-
    default_tool_pose_hypothesis(tube, Clause),
    assertion(Clause =@= (tool_pose(H, K, C, T) :- attached_end(H, K, back), in_tube_side(C, T, S),
                                                  attached_side(H, K, S), touching(K, C, back))).

test(both_forms_split_alike) :-
    default_tool_pose_hypothesis(tube, Clause),
    default_hypothesis(List),
    tool_pose_split(Clause, h, k, c, t, C1, P1),
    tool_pose_split(List, h, k, c, t, C2, P2),
    assertion(C1-P1 =@= C2-P2),
    assertion(P1 == [touching(k, c, back)]).

:- end_tests(default_hypothesis).

:- begin_tests(action_models).

test(find_tool,
     [true(Model =@= [[in_tube(_, _), tool(t), handle(t, h), gripper_empty], [above_tool(t, h)],
                      [above_tool(_, _)], []])]) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, find_tool(t, h), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(grip_tool_needs_a_graspable_tool,
     [true(Model == [[above_tool(t, h), gripper_empty, graspable(t)], [gripping(t, h)], [gripper_empty], []])]) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, grip_tool(t, h), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(position_tool) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, position_tool(t, k, c, u), Pre, Add, Del, Constraints),
    assertion(Pre =@= [gripping(t, H), hook(t, k), in_tube(c, u),
                       attached_end(H, k, back), in_tube_side(c, u, S), attached_side(H, k, S)]),
    assertion(Add == [touching(k, c, back)]),
    assertion(Del == [away_from(t, c)]),
    Pre = [gripping(t, Handle)|_],
    assertion(Constraints == [between_walls(t, u), before_back_wall(t, u), beside(Handle, c, u)]).

test(pull_cube) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, pull_cube(t, k, c, u), Pre, Add, Del, Constraints),
    assertion(Pre =@= [gripping(t, H), hook(t, k), in_tube(c, u),
                       attached_end(H, k, back), in_tube_side(c, u, S), attached_side(H, k, S),
                       touching(k, c, back)]),
    assertion(Add == [out_of_tube(c, u)]),
    assertion(Del =@= [in_tube(c, u), in_tube_side(c, u, _), in_tube_depth(c, u, _),
                       in_free_space(_, u)]),
    assertion(Constraints == []).

test(move_tool_away,
     [true(Model =@= [[gripping(t, _), cube(c)], [away_from(t, c)], [touching(_, c, _)], []])]) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, move_tool_away(t, c), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(ungrip_tool,
     [true(Model =@= [[gripping(t, _), cube(C), away_from(t, C)], [gripper_empty], [gripping(t, _)], []])]) :-
    default_hypothesis(Hyp),
    action(tube, Hyp, ungrip_tool(t), Pre, Add, Del, Constraints),
    Model = [Pre, Add, Del, Constraints].

test(six_actions,
     [true(Names == [find_tool, grip_tool, position_tool, pull_cube, move_tool_away, ungrip_tool])]) :-
    findall(Name, action_name(tube, Name), Names).

test(the_tool_use_actions_are_those_the_hypothesis_shapes,
     [true(Names == [position_tool, pull_cube])]) :-
    findall(Name, uses_tool_pose(tube, Name), Names).

test(the_tool_stays_held_through_placing_pulling_and_moving_it_away,
     [true(Names == [position_tool, pull_cube, move_tool_away])]) :-
    findall(Name, keeps_tool_held(tube, Name), Names).

:- end_tests(action_models).

:- begin_tests(tool_pose_hypothesis).

test(holds_in_the_world) :-
    positioned_state(State),
    default_hypothesis(Hyp),
    assertion(holds_in(State, Hyp, tool_1_grasp_1, tool_1_hook_1, cube, tube)).

test(another_clause_changes_position_tool) :-
    Hyp = (tool_pose(H, K, _, T) :- attached_end(H, K, back), in_free_space(H, T)),
    tool_pose_split(Hyp, h, k, c, t, Conditions, Placement),
    assertion(Conditions == [attached_end(h, k, back)]),
    assertion(Placement == [in_free_space(h, t)]),
    action(tube, Hyp, position_tool(tool, k, c, t), Pre, Add, _, _),
    Pre = [gripping(tool, Handle)|_],
    assertion(Add == [in_free_space(Handle, t)]).

test(another_list_changes_pull_cube) :-
    Hyp = [tool_pose(H, K, C, _), attached_side(H, K, left), touching(K, C, front)],
    action(tube, Hyp, pull_cube(t, k, c, u), Pre, _, _, _),
    assertion(Pre =@= [gripping(t, H2), hook(t, k), in_tube(c, u),
                       attached_side(H2, k, left), touching(k, c, front)]).

% Two hypotheses side by side: each call uses its own; neither is stored anywhere.
test(each_call_uses_its_own_hypothesis) :-
    default_hypothesis(Default),
    Other = [tool_pose(H, K, C, _), attached_side(H, K, right), touching(K, C, front)],
    action(tube, Other, position_tool(t, k, c, u), _, AddOther, _, _),
    action(tube, Default, position_tool(t, k, c, u), _, AddDefault, _, _),
    action(tube, Other, position_tool(t, k, c, u), _, AddOtherAgain, _, _),
    assertion(AddOther == [touching(k, c, front)]),
    assertion(AddDefault == [touching(k, c, back)]),
    assertion(AddOtherAgain == AddOther),
    assertion(var(H)).                                   % the hypothesis itself is not bound by a call

test(empty_body) :-
    tool_pose_split([tool_pose(_, _, _, _)], h, k, c, t, Conditions, Placement),
    assertion(Conditions-Placement == []-[]).

test(rejects_non_world_literal, [error(domain_error(world_literal, flies(_)))]) :-
    action(tube, [tool_pose(H, _, _, _), flies(H)], position_tool(t, k, c, u), _, _, _, _).

test(rejects_wrong_head, [error(type_error(tool_pose_head, pose(_)))]) :-
    tool_pose_split((pose(_) :- true), _, _, _, _, _, _).

test(rejects_non_hypothesis, [error(type_error(tool_pose_hypothesis, 42))]) :-
    tool_pose_split(42, _, _, _, _, _, _).

test(needs_a_hypothesis, [error(instantiation_error)]) :-
    action(tube, _, pull_cube(t, k, c, u), _, _, _, _).

:- end_tests(tool_pose_hypothesis).
