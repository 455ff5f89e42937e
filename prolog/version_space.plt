/*  version_space.plt -- plunit tests of version_space.pl: the LGG, h_g following h_s, the
    version space and the printing of hypotheses.

    Run alone with:  swipl -q -g run_tests -t halt prolog/version_space.plt

    The examples are the hand-written trials of tests/support/ilp_examples.pl.
*/

:- use_module(version_space).
:- use_module(subsumption, [covers/2]).
:- use_module('../tests/support/ilp_examples').
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(time)).

                 /*******************************
                 *           FIXTURES           *
                 *******************************/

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

test(init, G-Neg == [[]]-[]) :-
    demo(Demo),
    init_version_space(Demo, version_space(Hs, G, Pos, Neg)),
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
    VS1 = version_space(Hs1, G1, _, _),
    hs_literal(Hs1, 2, CubeLeft),
    assertion(G1 == [[CubeLeft]]),
    trial(2, [cube_side(right), hook_side(right)], Right),
    update_version_space(VS1, positive, Right, VS2),
    VS2 = version_space(Hs2, G2, Pos, Neg),
    expected_side_hs(Head, Body),
    assertion(clause_variant(Hs2, Head, Body)),
    hs_literal(Hs2, 2, CubeSide),
    hs_literal(Hs2, 4, HookSide),
    assertion(G2 == [[CubeSide, HookSide]]),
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
    VS = version_space(Hs, G, Pos, Neg),
    assertion(G = [_|_]),
    assertion(forall(member(P, Pos), covers(Hs, P))),
    forall(member(Hg, G),
           ( assertion(sub_body(Hg, Hs)),
             hg_clause(Hs, Hg, HgClause),
             assertion(forall(member(P, Pos), covers(HgClause, P))),
             assertion(rejects_all(Hs, Hg, Neg)),
             assertion(irredundant(Hs, Hg, Neg)),
             assertion(\+ memberchk(narrower(_, _), Hg)) )),
    % G is every clause of its size that is consistent with the examples: all equally small
    maplist(length, G, [Size|Sizes]),
    assertion(maplist(==(Size), Sizes)).

%   Two equally small clauses reject the one negative: a cube on the other wall, deeper, where the
%   demonstration's tool failed. G keeps both, rather than a tie decided by the order of terms; it
%   lists them in that order.
test(a_tie_between_minimum_clauses_is_kept) :-
    trial(1, [depth(shallow)], Demo),
    init_version_space(Demo, VS0),
    trial(1, [cube_side(right), depth(deep)], Imitation),
    update_version_space(VS0, negative, Imitation, version_space(Hs, G, _, _)),
    hs_literal(Hs, 2, CubeLeft),
    Hs = clause(_, Body, _),
    last(Body, Shallow),
    assertion(Shallow = in_tube_depth(_, _, shallow)),
    assertion(G == [[Shallow], [CubeLeft]]).        % in the standard order of their literals

%   update(+Outcome-Example, +VS0, -VS): foldl form of update_version_space/4.
update(Outcome-Example, VS0, VS) :-
    update_version_space(VS0, Outcome, Example, VS).

:- end_tests(version_space).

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
