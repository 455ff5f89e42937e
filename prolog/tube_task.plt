/*  Tests of the tube task's module: what task.pl reads of it, and its situation literals' meanings on boxes in
    the tube's frame (its outer box x 0..0.30, y -0.07..0.07; the cube 0.05 a side).
    Run alone: swipl -q -g run_tests -t halt prolog/tube_task.plt
*/
:- use_module(task).
:- use_module(tube_task, []).
:- use_module(geometry, [meaning/3, satisfied/1]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).

tube_box(box(0.0, -0.07, 0.30, 0.07)).

% cube_box(+Place, -Box): the cube against the left wall 0.08 deep, against the right one, deep, in front.
cube_box(left, box(0.08, 0.01, 0.13, 0.06)).
cube_box(right, box(0.08, -0.06, 0.13, -0.01)).
cube_box(deep, box(0.23, 0.01, 0.28, 0.06)).
cube_box(out, box(-0.10, 0.01, -0.05, 0.06)).

% holding(+Place, -Literals): the situation literals of the tube task whose meaning holds, the cube at Place.
holding(Place, Literals) :-
    cube_box(Place, Cube),
    tube_box(Tube),
    findall(L, ( task_situation(tube, L, cube-Cube, Boxes, Meaning),
                 maplist(=(outer(tube, Tube)), Boxes),
                 meaning(Meaning, slack(0.005, 0.005), Constraints),
                 satisfied(Constraints) ),
            Found),
    msort(Found, Literals).

:- begin_tests(tube_task).

test(goal_place_and_the_default_hypothesis) :-
    task_goal(tube, Goal), task_place(tube, Kind), task_default_hypothesis(tube, (Head :- Body)),
    assertion(Goal == out_of_tube(cube, tube)),
    assertion(Kind == tube),
    assertion(Head = tool_pose(_, _, _, _)),
    assertion(sub_term(in_tube_side(_, _, _), Body)).

test(in_the_tube_on_its_side_at_its_depth) :-
    holding(left, Left), holding(right, Right), holding(deep, Deep),
    assertion(Left == [in_tube(cube, tube), in_tube_depth(cube, tube, shallow), in_tube_side(cube, tube, left)]),
    assertion(Right == [in_tube(cube, tube), in_tube_depth(cube, tube, shallow), in_tube_side(cube, tube, right)]),
    assertion(Deep == [in_tube(cube, tube), in_tube_depth(cube, tube, deep), in_tube_side(cube, tube, left)]).

test(out_of_the_tube_and_nothing_else) :-
    holding(out, Out),
    assertion(Out == [out_of_tube(cube, tube)]).

test(what_the_pull_does) :-
    task_pending(tube, c, t, Pending), task_achieved(tube, c, t, Achieved), task_undone(tube, c, t, Undone),
    assertion(Pending == [in_tube(c, t)]),
    assertion(Achieved == [out_of_tube(c, t)]),
    assertion(memberchk(in_tube(c, t), Undone)).

test(the_limits_have_numeric_forms) :-
    task_limits(tube, tool, handle, cube, tube, Limits),
    State = [in_tube_side(cube, tube, left)],
    forall(member(Limit, Limits), task_constraint(tube, Limit, State, _, _)).

test(an_unknown_task_is_named, [error(domain_error(task, sweep))]) :-
    task_goal(sweep, _).

:- end_tests(tube_task).
