/*  subsumption.plt -- plunit tests of subsumption.pl: coverage, exact counting and the
    ranking of tools.

    Run alone with:  swipl -q -g run_tests -t halt prolog/subsumption.plt

    The examples are the hand-written trials of tests/support/ilp_examples.pl.
*/

:- use_module(subsumption).
:- use_module(version_space, [hg_clause/3]).
:- use_module('../tests/support/ilp_examples').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(pairs)).

                 /*******************************
                 *           FIXTURES           *
                 *******************************/

%   ranked_heads(+Ranked, -Heads): the Score-Head of each ranked candidate.
ranked_heads(Ranked, Heads) :-
    maplist(ranked_head, Ranked, Heads).

%   ranked_head(+Score-Candidate, -Score-Head): Head is the candidate's head.
ranked_head(Score-clause(Head, _, _), Score-Head).

                 /*******************************
                 *           COVERAGE           *
                 *******************************/

:- begin_tests(coverage).

test(hs_covers_its_positives) :-
    side_hs(Hs),
    demo(Demo),
    trial(2, [cube_side(right), hook_side(right)], Right),
    assertion(covers(Hs, Demo)),
    assertion(covers(Hs, Right)).

test(hs_rejects_a_different_trial, fail) :-
    demo_hs(Hs),
    trial(2, [cube_side(right), hook_side(right)], Right),
    covers(Hs, Right).

test(shared_variable_must_agree, fail) :-
    side_hs(Hs),
    trial(2, [cube_side(right), hook_side(left)], Crossed),
    covers(Hs, Crossed).

test(head_is_bound_first, fail) :-
    demo_hs(Hs),
    hg_clause(Hs, [attached_side(H, K, left)], C),
    Hs = clause(tool_pose(H, K, _, _), _, _),
    trial(4, [hook(1), hook_side(right)], clause(Head, Body, Types)),
    append(Body, [attached_side(tool_4_handle, tool_4_hook_2, left)], Body2),
    covers(C, clause(Head, Body2, Types)).

test(variables_bind_only_to_their_type) :-
    Hyp = clause(tool_pose(H, K, C, T), [touching(X, C, back)],
                 [H-handle, K-hook, C-cube, T-tube, X-hook]),
    Types = [h-handle, k-hook, cube-cube, tube-tube],
    assertion(\+ covers(Hyp, clause(tool_pose(h, k, cube, tube),
                                    [touching(h, cube, back)], Types))),
    assertion(covers(Hyp, clause(tool_pose(h, k, cube, tube),
                                 [touching(k, cube, back)], Types))).

test(true_covers_any_well_typed_head) :-
    demo_hs(Hs),
    hg_clause(Hs, [], True),
    trial(5, [narrow(false), touching(false)], Example),
    assertion(covers(True, Example)),
    Example = clause(tool_pose(Hd, Hk, Cb, Tb), Body, Types),
    assertion(\+ covers(True, clause(tool_pose(Hk, Hd, Cb, Tb), Body, Types))).

test(count_all, N == 8) :-
    side_hs(Hs),
    trial(3, [], Example),
    count_covered(Hs, Example, N).

test(count_missing_literals, N == 6) :-
    demo_hs(Hs),
    trial(3, [narrow(false), hook_end(front)], Example),
    count_covered(Hs, Example, N).

test(count_one_consistent_substitution, N == 7) :-
    side_hs(Hs),
    trial(3, [cube_side(left), hook_side(right)], Example),
    count_covered(Hs, Example, N).

test(count_is_exhaustive, N == 2) :-
    % a greedy match taking touching(..., back) first would then miss in_tube_side(..., left)
    Hs = clause(tool_pose(H, K, C, T),
                [touching(K, C, Face), in_tube_side(C, T, Face)],
                [H-handle, K-hook, C-cube, T-tube, Face-value]),
    Example = clause(tool_pose(h, k, cube, tube),
                     [touching(k, cube, back), touching(k, cube, left),
                      in_tube_side(cube, tube, left)],
                     [h-handle, k-hook, cube-cube, tube-tube]),
    count_covered(Hs, Example, N).

test(count_fails_on_ill_typed_head, fail) :-
    demo_hs(Hs),
    count_covered(Hs, clause(tool_pose(k, h, cube, tube), [],
                             [h-handle, k-hook, cube-cube, tube-tube]), _).

:- end_tests(coverage).

                 /*******************************
                 *            RANKING           *
                 *******************************/

%   scene(-Candidates): one candidate per tool and hook, the cube against the left wall.
scene([Right, Wide, Double1, Double2, Good]) :-
    trial(2, [hook_side(right)], Right),
    trial(3, [narrow(false)], Wide),
    trial(4, [hook(1), hook_end(front)], Double1),
    trial(4, [hook(2)], Double2),
    trial(1, [], Good).

:- begin_tests(ranking).

test(hg_filters_hs_ranks, Heads == [ 8-tool_pose(tool_1_handle, tool_1_hook_1, cube, tube),
                                     8-tool_pose(tool_4_handle, tool_4_hook_2, cube, tube),
                                     7-tool_pose(tool_3_handle, tool_3_hook_1, cube, tube),
                                     7-tool_pose(tool_4_handle, tool_4_hook_1, cube, tube)
                                   ]) :-
    demo_hs(Hs),
    hs_literal(Hs, 4, Side),
    scene(Candidates),
    rank_tools(Hs, [Side], Candidates, Ranked),
    ranked_heads(Ranked, Heads).

test(ranking_ignores_input_order) :-
    demo_hs(Hs),
    hs_literal(Hs, 4, Side),
    scene(Candidates),
    reverse(Candidates, Reversed),
    rank_tools(Hs, [Side], Candidates, Ranked1),
    rank_tools(Hs, [Side], Reversed, Ranked2),
    assertion(Ranked1 == Ranked2).

test(hg_and_hs_under_one_substitution, Heads == [8-tool_pose(tool_1_handle, tool_1_hook_1, cube, tube),
                                                 7-tool_pose(tool_3_handle, tool_3_hook_1, cube, tube)]) :-
    side_hs(Hs),
    hs_literal(Hs, 2, CubeSide),
    trial(1, [], Good),
    trial(2, [hook_side(right)], Crossed),
    trial(3, [narrow(false)], Wide),
    rank_tools(Hs, [CubeSide], [Wide, Crossed, Good], Ranked),
    ranked_heads(Ranked, Heads0),
    assertion(Heads0 = [8-_, 7-_, 7-_]),
    hs_literal(Hs, 4, HookSide),
    rank_tools(Hs, [CubeSide, HookSide], [Wide, Crossed, Good], Ranked2),
    ranked_heads(Ranked2, Heads).

test(ranked_candidates_are_the_inputs) :-
    demo_hs(Hs),
    scene(Candidates),
    rank_tools(Hs, [], Candidates, Ranked),
    pairs_values(Ranked, Ranked1),
    msort(Ranked1, Sorted),
    msort(Candidates, Sorted).

test(none_fit, Ranked == []) :-
    demo_hs(Hs),
    hs_literal(Hs, 3, End),
    trial(2, [hook_end(front)], Front),
    rank_tools(Hs, [End], [Front], Ranked).

:- end_tests(ranking).
