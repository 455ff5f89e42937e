/*  hg_search.plt -- plunit tests of hg_search.pl: negative-based reduction, minimum where
    greedy set cover is not, and greedy beyond the search's budget.

    Run alone with:  swipl -q -g run_tests -t halt prolog/hg_search.plt

    The examples are the hand-written trials of tests/support/ilp_examples.pl.
*/

:- use_module(hg_search).
:- use_module(version_space, [initial_hs/2]).
:- use_module('../tests/support/ilp_examples').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(time)).

                 /*******************************
                 *   NEGATIVE-BASED REDUCTION   *
                 *******************************/

:- begin_tests(reduction).

test(hook_on_the_wrong_side) :-
    demo_hs(Hs),
    demo(Demo),
    trial(2, [hook_side(right)], Negative),
    specialise_hg(Hs, [], [Negative], [Demo], Hg),
    hs_literal(Hs, 4, Side),
    assertion(Side = attached_side(_, _, left)),
    assertion(Hg == [Side]).

test(hook_at_the_wrong_end) :-
    demo_hs(Hs),
    demo(Demo),
    trial(2, [hook_end(front)], Negative),
    specialise_hg(Hs, [], [Negative], [Demo], Hg),
    hs_literal(Hs, 3, End),
    assertion(End = attached_end(_, _, back)),
    assertion(Hg == [End]).

test(side_literals_when_only_together_they_reject) :-
    side_hs(Hs),
    trial(3, [cube_side(right), hook_side(left)], Negative),
    specialise_hg(Hs, [], [Negative], [], Hg),
    hs_literal(Hs, 2, CubeSide),
    hs_literal(Hs, 4, HookSide),
    assertion(Hg == [CubeSide, HookSide]).

test(placement_literal_never_picked, Hg == []) :-
    % only touching(Hook, Cube, back), a placement literal, rejects the negative: it stays accepted
    demo_hs(Hs),
    trial(2, [touching(false)], Negative),
    hs_literal(Hs, 7, Touching),
    assertion(Touching = touching(_, _, back)),
    specialise_hg(Hs, [], [Negative], [], Hg).

test(placement_literal_never_picked_beside_a_condition) :-
    % touching alone would reject both negatives; the hook's end rejects one, and only that
    demo_hs(Hs),
    trial(2, [hook_end(front), touching(false)], N1),
    trial(3, [touching(false)], N2),
    specialise_hg(Hs, [], [N1, N2], [], Hg),
    hs_literal(Hs, 3, End),
    assertion(Hg == [End]).

test(placement_literal_in_no_component) :-
    % touching(Hook, Cube, Face) shares Face with no condition: the crossed sides need both side
    % literals, and the missing placement adds nothing to them
    side_hs(clause(Head, Body0, Types0)),
    Head = tool_pose(_, Hook, Cube, _),
    append(Body0, [touching(Hook, Cube, Face)], Body),
    Hs = clause(Head, Body, [Face-value|Types0]),
    trial(3, [cube_side(right), hook_side(left), touching(false)], Negative),
    specialise_hg(Hs, [], [Negative], [], Hg),
    assertion(forall(member(L, Hg), condition_literal(L))),
    hs_literal(Hs, 2, CubeSide),
    hs_literal(Hs, 4, HookSide),
    assertion(Hg == [CubeSide, HookSide]).

test(tie_goes_by_standard_order_not_hs_order) :-
    % attached_end(.., back) and narrower(..) each reject the negative alone: narrower/2 comes
    % first in the standard order (arity first), whatever the order of h_s
    demo_hs(clause(Head, Body, Types)),
    trial(2, [hook_end(front), narrow(false)], Negative),
    specialise_hg(clause(Head, Body, Types), [], [Negative], [], Hg1),
    reverse(Body, Reversed),
    specialise_hg(clause(Head, Reversed, Types), [], [Negative], [], Hg2),
    hs_literal(clause(Head, Body, Types), 5, Narrower),
    assertion(Hg1 == [Narrower]),
    assertion(Hg2 == [Narrower]).

test(tie_keeps_the_given_hg) :-
    demo_hs(Hs),
    trial(2, [hook_end(front), narrow(false)], Negative),
    hs_literal(Hs, 3, End),
    specialise_hg(Hs, [End], [Negative], [], Hg),
    assertion(Hg == [End]).

%   greedy_trap(-Negatives): eight negatives of the demonstration on which greedy set cover is
%   not minimum: in_tube_side rejects five of them, so greedy takes it first, then (a tie, by
%   h_s order) attached_end and attached_side, irredundant; attached_side and narrower alone
%   reject all eight.
greedy_trap([N1, N2, N3, N4, N5, N6, N7, N8]) :-
    trial(2, [cube_side(right), narrow(false)], N1),
    trial(3, [cube_side(right), narrow(false)], N2),
    trial(4, [cube_side(right), narrow(false)], N3),
    trial(5, [narrow(false), hook_end(front)], N4),
    trial(6, [cube_side(right), hook_side(right)], N5),
    trial(7, [cube_side(right), hook_side(right)], N6),
    trial(8, [hook_side(right), hook_end(front)], N7),
    trial(9, [hook_side(right)], N8).

test(minimum_where_greedy_is_not) :-
    demo_hs(Hs),
    demo(Demo),
    greedy_trap(Negatives),
    numlist(1, 6, Conditions),
    hg_search:greedy_hg(Hs, Conditions, [], Negatives, [Demo], Greedy),
    assertion(Greedy == [2, 3, 4]),
    maplist(hs_literal(Hs), Greedy, GreedyHg),
    assertion(irredundant(Hs, GreedyHg, Negatives)),
    specialise_hg(Hs, [], Negatives, [Demo], Hg),
    hs_literal(Hs, 4, Side),
    hs_literal(Hs, 5, Narrower),
    assertion(Hg == [Side, Narrower]),
    assertion(rejects_all(Hs, Hg, Negatives)).

test(beyond_the_budget_the_greedy_result) :-
    % 74 more conditions that every example satisfies: the pairs alone exceed the budget
    demo(clause(Head, Body0, Types)),
    Head = tool_pose(Handle, _, _, _),
    padding(Handle, Padding),
    append(Body0, Padding, Body),
    initial_hs(clause(Head, Body, Types), Hs),
    greedy_trap(Negatives0),
    maplist(padded, Negatives0, Negatives),
    call_with_time_limit(20, specialise_hg(Hs, [], Negatives, [], Hg)),
    hs_literal(Hs, 2, CubeSide),
    hs_literal(Hs, 3, End),
    hs_literal(Hs, 4, Side),
    assertion(Hg == [CubeSide, End, Side]).

%   padding(+Handle, -Literals): mark_I(Handle) for I in 1..74.
padding(Handle, Literals) :-
    numlist(1, 74, Is),
    maplist(mark(Handle), Is, Literals).

mark(Handle, I, L) :-
    atom_concat(mark_, I, Name),
    L =.. [Name, Handle].

%   padded(+Example, -Padded): Example with the padding literals about its handle.
padded(clause(Head, Body0, Types), clause(Head, Body, Types)) :-
    Head = tool_pose(Handle, _, _, _),
    padding(Handle, Padding),
    append(Body0, Padding, Body).

test(each_condition_where_needed) :-
    % touching, missing from three negatives, is a placement literal: each of those needs its
    % own condition
    demo_hs(Hs),
    trial(2, [touching(false), hook_end(front)], N1),
    trial(3, [touching(false), hook_side(right)], N2),
    trial(4, [touching(false), narrow(false)], N3),
    trial(5, [hook_end(front)], N4),
    trial(6, [hook_side(right)], N5),
    trial(7, [narrow(false)], N6),
    Negatives = [N1, N2, N3, N4, N5, N6],
    specialise_hg(Hs, [], Negatives, [], Hg),
    hs_literal(Hs, 3, End),
    hs_literal(Hs, 4, Side),
    hs_literal(Hs, 5, Narrower),
    assertion(Hg == [End, Side, Narrower]),
    assertion(rejects_all(Hs, Hg, Negatives)),
    assertion(irredundant(Hs, Hg, Negatives)).

test(old_literal_no_longer_needed_is_pruned) :-
    demo_hs(Hs),
    hs_literal(Hs, 5, Narrower),
    trial(2, [hook_end(front)], Negative),
    specialise_hg(Hs, [Narrower], [Negative], [], Hg),
    hs_literal(Hs, 3, End),
    assertion(Hg == [End]).

test(old_literals_kept_while_needed) :-
    demo_hs(Hs),
    hs_literal(Hs, 5, Narrower),
    trial(2, [narrow(false)], N1),
    trial(3, [hook_end(front)], N2),
    specialise_hg(Hs, [Narrower], [N1, N2], [], Hg),
    hs_literal(Hs, 3, End),
    assertion(Hg == [End, Narrower]).

test(positives_stay_accepted) :-
    % narrower would be preferred (tie_goes_by_standard_order_not_hs_order), but a positive with
    % a wide hook rules it out
    demo_hs(Hs),
    trial(2, [hook_end(front), narrow(false)], Negative),
    trial(3, [narrow(false)], Positive),
    specialise_hg(Hs, [], [Negative], [Positive], Hg),
    hs_literal(Hs, 3, End),
    assertion(Hg == [End]).

test(negative_covered_by_hs_is_left, Hg == []) :-
    demo_hs(Hs),
    trial(2, [], Negative),
    specialise_hg(Hs, [], [Negative], [], Hg).

test(no_negatives_no_literals, Hg == []) :-
    demo_hs(Hs),
    specialise_hg(Hs, [], [], [], Hg).

test(hg_must_be_part_of_hs, error(domain_error(hg_sublist_of_hs_body, _))) :-
    demo_hs(Hs),
    specialise_hg(Hs, [attached_side(_, _, left)], [], [], _).

:- end_tests(reduction).
