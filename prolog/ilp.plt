/*  ilp.plt -- plunit tests of ilp.pl.

    Run alone with:  swipl -q -g run_tests -t halt prolog/ilp.plt

    The examples are hand-written trials in the world's vocabulary (docs/conventions.md): a cube
    in a tube, against its left or right wall, and tool_N with handle tool_N_handle and hooks
    tool_N_hook_I. Attribute values are given kinds (left-value(side), back-value(end)) so that
    generalised variables read Side and End.
*/

:- use_module(ilp).
:- use_module(library(plunit)).
:- use_module(library(option)).
:- use_module(library(lists)).
:- use_module(library(time)).

                 /*******************************
                 *           FIXTURES           *
                 *******************************/

%   tool_parts(+N, +I, -Tool, -Handle, -Hook): tool_N's ids, with its hook number I.
tool_parts(N, I, Tool, Handle, Hook) :-
    format(atom(Tool), 'tool_~w', [N]),
    format(atom(Handle), 'tool_~w_handle', [N]),
    format(atom(Hook), 'tool_~w_hook_~w', [N, I]).

%   trial(+N, +Options, -Example): the example of a trial with tool_N: the literals true before
%   the tool action. Options (defaults): cube_side(left), hook(1), hook_side(left),
%   hook_end(back), narrow(true) (the hook is narrower than the handle), touching(true) (the
%   hook touches the cube's back).
trial(N, Options, clause(tool_pose(Handle, Hook, cube, tube), Body, Types)) :-
    option(hook(I), Options, 1),
    tool_parts(N, I, Tool, Handle, Hook),
    option(cube_side(CubeSide), Options, left),
    option(hook_side(HookSide), Options, left),
    option(hook_end(HookEnd), Options, back),
    option(narrow(Narrow), Options, true),
    option(touching(Touching), Options, true),
    Candidates = [ true-in_tube(cube, tube),
                   true-in_tube_side(cube, tube, CubeSide),
                   true-attached_end(Handle, Hook, HookEnd),
                   true-attached_side(Handle, Hook, HookSide),
                   Narrow-narrower(Hook, Handle),
                   true-longer(Handle, tube),
                   Touching-touching(Hook, cube, back),
                   true-in_free_space(Handle, tube),
                   true-gripping(Tool)
                 ],
    include(kept, Candidates, Held),
    pairs_values(Held, Body),
    trial_types(Tool, Handle, Hook, Types).

%   kept(+Flag-Literal): the literal is part of the trial.
kept(true-_).

%   trial_types(+Tool, +Handle, +Hook, -Types): the typing of a trial's objects and attributes.
trial_types(Tool, Handle, Hook,
            [ Handle-handle, Hook-hook, cube-cube, tube-tube, Tool-tool,
              left-value(side), right-value(side),
              back-value(end), front-value(end), middle-value(end)
            ]).

%   demo(-Example): the teacher's demonstration: tool_1, cube and hook on the left.
demo(Example) :-
    trial(1, [], Example).

%   demo_hs(-Hs): h_s after the demonstration.
demo_hs(Hs) :-
    demo(Demo),
    initial_hs(Demo, Hs).

%   side_hs(-Hs): h_s after the demonstration and a success with the cube and hook on the right.
side_hs(Hs) :-
    demo(Demo),
    trial(2, [cube_side(right), hook_side(right)], Right),
    lgg(Demo, Right, Hs).

%   faces_example(+N, +Faces, -Example): tool_N's hook and handle touch the cube on each of the
%   Faces, and the cube is on each of them in the tube (untyped attribute values).
faces_example(N, Faces, clause(tool_pose(Handle, Hook, cube, tube), Body,
                               [Handle-handle, Hook-hook, cube-cube, tube-tube])) :-
    tool_parts(N, 1, _, Handle, Hook),
    foldl(face_literals(Handle, Hook), Faces, Body, []).

%   face_literals(+Handle, +Hook, +Face, -Body, ?Tail): the literals of one face (foldl form).
face_literals(Handle, Hook, Face,
              [touching(Hook, cube, Face), touching(Handle, cube, Face),
               in_tube_side(cube, tube, Face)|Tail], Tail).

%   expected_demo_hs(-Head, -Body): h_s after the demonstration, written by hand.
expected_demo_hs(tool_pose(Handle, Hook, Cube, Tube),
                 [ in_tube(Cube, Tube),
                   in_tube_side(Cube, Tube, left),
                   attached_end(Handle, Hook, back),
                   attached_side(Handle, Hook, left),
                   narrower(Hook, Handle),
                   longer(Handle, Tube),
                   touching(Hook, Cube, back),
                   in_free_space(Handle, Tube)
                 ]).

%   expected_side_hs(-Head, -Body): side_hs/1 written by hand: the side the cube is on is the
%   side the hook is attached on.
expected_side_hs(tool_pose(Handle, Hook, Cube, Tube),
                 [ in_tube(Cube, Tube),
                   in_tube_side(Cube, Tube, Side),
                   attached_end(Handle, Hook, back),
                   attached_side(Handle, Hook, Side),
                   narrower(Hook, Handle),
                   longer(Handle, Tube),
                   touching(Hook, Cube, back),
                   in_free_space(Handle, Tube)
                 ]).

%   clause_variant(+Clause, +Head, +Body): Clause's head and body are a variant of Head and Body.
clause_variant(clause(H, B, _), Head, Body) :-
    H-B =@= Head-Body.

%   sub_body(+Hg, +Hs): every literal of Hg is (==) a literal of Hs's body.
sub_body(Hg, clause(_, Body, _)) :-
    forall(member(L, Hg), ( member(B, Body), B == L )).

%   hs_literal(+Hs, +N, -L): L is the N-th literal of Hs's body (the same term).
hs_literal(clause(_, Body, _), N, L) :-
    nth1(N, Body, L).

%   irredundant(+Hs, +Hg, +Negatives): dropping any literal of Hg lets one of the Negatives in.
irredundant(Hs, Hg, Negatives) :-
    forall(select(_, Hg, Smaller),
           ( hg_clause(Hs, Smaller, C),
             member(N, Negatives),
             covers(C, N)
           )).

%   rejects_all(+Hs, +Hg, +Negatives): h_g covers none of the Negatives.
rejects_all(Hs, Hg, Negatives) :-
    hg_clause(Hs, Hg, C),
    forall(member(N, Negatives), \+ covers(C, N)).

%   ranked_heads(+Ranked, -Heads): the Score-Head of each ranked candidate.
ranked_heads(Ranked, Heads) :-
    maplist(ranked_head, Ranked, Heads).

%   ranked_head(+Score-Candidate, -Score-Head): Head is the candidate's head.
ranked_head(Score-clause(Head, _, _), Score-Head).

%   printed(+Clause, -String): String is Clause as portray_hypothesis/2 writes it.
printed(Clause, String) :-
    with_output_to(string(String), portray_hypothesis(current_output, Clause)).

                 /*******************************
                 *             LGG              *
                 *******************************/

:- begin_tests(lgg).

test(initial_hs_variabilises_objects) :-
    demo_hs(Hs),
    expected_demo_hs(Head, Body),
    assertion(clause_variant(Hs, Head, Body)).

test(initial_hs_types, Types =@= [H-handle, K-hook, C-cube, T-tube,
                                  left-value(side), back-value(end)]) :-
    demo_hs(clause(tool_pose(H, K, C, T), _, Types)).

test(shared_variable_where_examples_agree) :-
    side_hs(Hs),
    expected_side_hs(Head, Body),
    assertion(clause_variant(Hs, Head, Body)).

test(shared_variable_is_typed) :-
    side_hs(clause(_, Body, Types)),
    memberchk(attached_side(_, _, Side), Body),
    assertion(var(Side)),
    member(V-Type, Types), V == Side, !,
    assertion(Type == value(side)).

test(hs_generalised_like_the_ground_lgg) :-
    demo_hs(Hs0),
    trial(2, [cube_side(right), hook_side(right)], Right),
    lgg(Hs0, Right, Hs),
    side_hs(Ground),
    assertion(Hs =@= Ground).

test(no_shared_variable_where_examples_disagree) :-
    demo(Demo),
    trial(2, [cube_side(right)], Other),
    lgg(Demo, Other, clause(Head, Body, _)),
    Head = tool_pose(Handle, Hook, Cube, Tube),
    assertion(nth1(2, Body, in_tube_side(Cube, Tube, _))),
    assertion(nth1(4, Body, attached_side(Handle, Hook, left))).

test(different_differences_different_variables) :-
    demo(Demo),
    trial(2, [cube_side(right), hook_side(right), hook_end(front)], Other),
    lgg(Demo, Other, clause(tool_pose(Handle, Hook, _, _), Body, _)),
    memberchk(attached_end(Handle, Hook, End), Body),
    memberchk(attached_side(Handle, Hook, Side), Body),
    assertion(var(End)),
    assertion(var(Side)),
    assertion(End \== Side).

test(literal_in_one_clause_only_is_dropped) :-
    demo(Demo),
    trial(2, [narrow(false)], Wide),
    lgg(Demo, Wide, clause(_, Body, _)),
    assertion(\+ memberchk(narrower(_, _), Body)),
    assertion(length(Body, 7)).

test(pairs_of_different_types_are_dropped) :-
    demo(Demo),
    tool_parts(2, 1, _, H, K),
    trial_types(tool_2, H, K, Types),
    Other = clause(tool_pose(H, K, cube, tube),
                   [ in_tube(cube, tube),
                     narrower(H, K),               % handle, hook: swapped
                     touching(H, cube, back)       % the handle touches the cube
                   ], Types),
    lgg(Demo, Other, Lgg),
    assertion(clause_variant(Lgg, tool_pose(_, _, C, T), [in_tube(C, T)])).

test(attribute_kinds_must_agree) :-
    demo(clause(Head, Body, Types)),
    Head = tool_pose(H, K, _, _),
    once(select(attached_end(H, K, back), Body, attached_end(H, K, left), Body2)),
    lgg(clause(Head, Body, Types), clause(Head, Body2, Types), clause(_, Lgg, _)),
    assertion(\+ memberchk(attached_end(_, _, _), Lgg)).

test(untyped_attributes_generalise_to_value) :-
    demo(clause(H1, B1, _)),
    trial(2, [hook_side(right), cube_side(right)], clause(H2, B2, _)),
    T1 = [tool_1_handle-handle, tool_1_hook_1-hook, cube-cube, tube-tube, tool_1-tool],
    T2 = [tool_2_handle-handle, tool_2_hook_1-hook, cube-cube, tube-tube, tool_2-tool],
    lgg(clause(H1, B1, T1), clause(H2, B2, T2), Lgg),
    Lgg = clause(_, Body, Types),
    memberchk(attached_side(_, _, Side), Body),
    member(V-Type, Types), V == Side, !,
    assertion(Type == value),
    printed(Lgg, String),
    assertion(sub_string(String, _, _, _, "attached_side(Handle, Hook, Value)")).

test(unlinked_literal_dropped_linked_kept) :-
    demo(clause(Head, Body, Types)),
    lgg(clause(Head, Body, Types), clause(Head, Body, Types), clause(_, Lgg, _)),
    assertion(\+ memberchk(gripping(_), Lgg)),
    Head = tool_pose(Handle, _, _, _),
    append(Body, [part_of(Handle, tool_1)], Linked),
    lgg(clause(Head, Linked, Types), clause(Head, Linked, Types), clause(_, Lgg2, _)),
    memberchk(gripping(Tool), Lgg2),
    assertion(var(Tool)),
    assertion((memberchk(part_of(_, Tool2), Lgg2), Tool2 == Tool)).

test(redundant_literal_reduced_away) :-
    demo(Demo),
    trial(2, [], clause(Head, Body, Types)),
    Head = tool_pose(_, Hook, _, _),
    append(Body, [touching(Hook, cube, front), in_tube(cube, tube)], Body2),
    lgg(Demo, clause(Head, Body2, Types), Lgg),
    expected_demo_hs(EHead, EBody),
    assertion(clause_variant(Lgg, EHead, EBody)).

test(lgg_with_covered_example_is_a_variant) :-
    side_hs(Hs),
    trial(3, [], Example),
    lgg(Hs, Example, Hs1),
    assertion(Hs1 =@= Hs).

test(many_alternatives_reduce_quickly) :-
    % 3 x 4 faces give 36 paired literals; all but the faces both examples touch fold away
    faces_example(1, [left, back, front], E1),
    faces_example(2, [right, back, front, middle], E2),
    call_with_time_limit(10, lgg(E1, E2, Lgg)),
    assertion(clause_variant(Lgg, tool_pose(H, K, C, T),
                             [ touching(K, C, back), touching(H, C, back),
                               in_tube_side(C, T, back),
                               touching(K, C, front), touching(H, C, front),
                               in_tube_side(C, T, front)
                             ])).

test(different_heads_do_not_generalise, fail) :-
    demo(Demo),
    lgg(Demo, clause(other(cube), [in_tube(cube, tube)], [cube-cube, tube-tube]), _).

test(deterministic) :-
    findall(Hs, side_hs(Hs), [One]),
    side_hs(Two),
    assertion(One =@= Two).

:- end_tests(lgg).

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
    ilp:greedy_hg(Hs, Conditions, [], Negatives, [Demo], Greedy),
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

                 /*******************************
                 *    H_G FOLLOWS H_S, TRIALS   *
                 *******************************/

:- begin_tests(version_space).

test(hg_follows_a_generalised_literal) :-
    demo_hs(Hs),
    hs_literal(Hs, 2, CubeLeft),
    trial(2, [cube_side(right), hook_side(right)], Right),
    generalise(Hs, [CubeLeft], Right, Hs1, Hg1),
    hs_literal(Hs1, 2, CubeSide),
    assertion(CubeSide = in_tube_side(_, _, Side)),
    assertion(var(Side)),
    assertion(Hg1 == [CubeSide]).

test(hg_literal_dropped_with_its_generalisation, Hg1 == []) :-
    demo_hs(Hs),
    hs_literal(Hs, 5, Narrower),
    trial(2, [narrow(false)], Wide),
    generalise(Hs, [Narrower], Wide, _, Hg1).

test(hg_kept_where_hs_did_not_change) :-
    demo_hs(Hs),
    hs_literal(Hs, 3, End),
    trial(2, [narrow(false)], Wide),
    generalise(Hs, [End], Wide, Hs1, Hg1),
    hs_literal(Hs1, 3, End1),
    assertion(End1 = attached_end(_, _, back)),
    assertion(Hg1 == [End1]).

test(hg_follows_through_a_folded_literal) :-
    % touching(.., front) generalises with the positive to touching(Hook, Cube, X), which the
    % reduction folds onto touching(Hook, Cube, back): h_g follows it there
    demo(clause(Head, Body, Types)),
    Head = tool_pose(_, Hook, _, _),
    append(Body, [touching(Hook, cube, front)], Body2),
    initial_hs(clause(Head, Body2, Types), Hs),
    hs_literal(Hs, 9, Front),
    assertion(Front = touching(_, _, front)),
    trial(2, [], Positive),
    generalise(Hs, [Front], Positive, Hs1, Hg1),
    hs_literal(Hs1, 7, Back),
    assertion(Back = touching(_, _, back)),
    assertion(Hg1 == [Back]).

test(init, Hg-Neg == []-[]) :-
    demo(Demo),
    init_version_space(Demo, version_space(Hs, Hg, Pos, Neg)),
    demo_hs(Expected),
    assertion(Hs =@= Expected),
    assertion(Pos == [Demo]).

%   The paper's second and third trials: imitating the demonstration fails once the cube is on
%   the right; the success with the hook on the right then teaches that the hook's side is the
%   cube's side.
test(the_hook_side_is_the_cube_side) :-
    demo(Demo),
    init_version_space(Demo, VS0),
    trial(1, [cube_side(right)], Imitation),
    update_version_space(VS0, negative, Imitation, VS1),
    VS1 = version_space(Hs1, Hg1, _, _),
    hs_literal(Hs1, 2, CubeLeft),
    assertion(Hg1 == [CubeLeft]),
    trial(2, [cube_side(right), hook_side(right)], Right),
    update_version_space(VS1, positive, Right, VS2),
    VS2 = version_space(Hs2, Hg2, Pos, Neg),
    expected_side_hs(Head, Body),
    assertion(clause_variant(Hs2, Head, Body)),
    hs_literal(Hs2, 2, CubeSide),
    hs_literal(Hs2, 4, HookSide),
    assertion(Hg2 == [CubeSide, HookSide]),
    assertion(Pos == [Demo, Right]),
    assertion(Neg == [Imitation]).

test(invariants_over_a_run) :-
    demo(Demo),
    init_version_space(Demo, VS0),
    trial(1, [cube_side(right)], E1),
    trial(2, [cube_side(right), hook_side(right)], E2),
    trial(3, [hook_end(front)], E3),
    trial(4, [narrow(false)], E4),
    foldl(update, [negative-E1, positive-E2, negative-E3, positive-E4], VS0, VS),
    VS = version_space(Hs, Hg, Pos, Neg),
    assertion(sub_body(Hg, Hs)),
    assertion(forall(member(P, Pos), covers(Hs, P))),
    hg_clause(Hs, Hg, HgClause),
    assertion(forall(member(P, Pos), covers(HgClause, P))),
    assertion(rejects_all(Hs, Hg, Neg)),
    assertion(irredundant(Hs, Hg, Neg)),
    assertion(\+ memberchk(narrower(_, _), Hg)).

%   update(+Outcome-Example, +VS0, -VS): foldl form of update_version_space/4.
update(Outcome-Example, VS0, VS) :-
    update_version_space(VS0, Outcome, Example, VS).

:- end_tests(version_space).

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

                 /*******************************
                 *            PRINTING          *
                 *******************************/

:- begin_tests(printing).

test(hs_as_prolog, String == "tool_pose(Handle, Hook, Cube, Tube) :-\n    \c
                              in_tube(Cube, Tube),\n    \c
                              in_tube_side(Cube, Tube, Side),\n    \c
                              attached_end(Handle, Hook, back),\n    \c
                              attached_side(Handle, Hook, Side),\n    \c
                              narrower(Hook, Handle),\n    \c
                              longer(Handle, Tube),\n    \c
                              touching(Hook, Cube, back),\n    \c
                              in_free_space(Handle, Tube).\n") :-
    side_hs(Hs),
    printed(Hs, String).

test(true_as_a_fact, String == "tool_pose(_Handle, _Hook, _Cube, _Tube).\n") :-
    demo_hs(Hs),
    hg_clause(Hs, [], True),
    printed(True, String).

test(singletons_marked, String == "tool_pose(Handle, Hook, _Cube, _Tube) :-\n    \c
                                   attached_side(Handle, Hook, left).\n") :-
    demo_hs(Hs),
    hs_literal(Hs, 4, Side),
    hg_clause(Hs, [Side], C),
    printed(C, String).

test(names_numbered_per_type, Names == ['Handle', 'Hook', 'Cube', 'Tube', '_Hook2', '_Side']) :-
    Clause = clause(tool_pose(H, K, C, T),
                    [in_free_space(H, T), touching(K, C, back), touching(K2, C, S)],
                    [H-handle, K-hook, C-cube, T-tube, K2-hook, S-value(side)]),
    hypothesis_variable_names(Clause, Bindings),
    maplist(binding_name, Bindings, Names).

%   binding_name(+Name=Var, -Name): the name of a variable binding.
binding_name(Name=_, Name).

test(printed_text_reads_back) :-
    side_hs(Hs),
    printed(Hs, String),
    term_string(Term, String),
    Hs = clause(Head, Body, _),
    Term = (Head1 :- Conj),
    comma_list(Conj, Body1),
    assertion(Head1-Body1 =@= Head-Body).

:- end_tests(printing).
