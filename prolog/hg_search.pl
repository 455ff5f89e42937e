/*  hg_search.pl -- the search for h_g, the most general clause of the version space, by
    negative-based reduction (Wicaksono & Sammut, section 5, Algorithm 2).

    A failure specialises h_g: it gains literals of h_s that the failed trial lacked. The version
    space's general boundary G is every minimum set of conditions of h_s that rejects every negative
    the conditions can reject while accepting every positive: an exact search by size, bounded above
    by a greedy set cover, which is also the answer when the exact search would take too long. Each
    h_g is a sub-list of h_s's body (subsumption.pl), kept here as the ordset of its positions in h_s.
*/

:- module(hg_search,
          [ minimum_hgs/5,              % +Hs, +Hg, +Negatives, +Positives, -G
            specialise_hg/5,            % +Hs, +Hg, +Negatives, +Positives, -NewHg
            condition_literal/1         % +Literal
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(vocabulary, [tool_placement_literal/1]).
:- use_module(subsumption, [covers/2, hg_positions/3, type_of/3, numbered/3, eq_member/2,
                            shares_variable/2, reachable_variables/3]).

%!  condition_literal(+Literal) is semidet.
%
%   Literal is a condition, not a placement literal: h_g is made of conditions. h_s holds two kinds
%   of literals: conditions (structural and relational literals and the cube's situation:
%   attached_end, narrower, in_tube_side, ...), which hold or not when a tool is chosen, and
%   placement literals (vocabulary:tool_placement_literal/1: touching/3, in_free_space/2,
%   away_from/2), which the constraint solver makes true by moving the tool. A placement literal is
%   never added to h_g, even when it alone would reject a negative: the solver's failure to reach a
%   placement is no evidence about the tool. Placement literals stay in h_s, where the solver finds
%   them, and count in the ranking like any other.
condition_literal(Literal) :-
    \+ tool_placement_literal(Literal).

%!  minimum_hgs(+Hs, +Hg, +Negatives, +Positives, -G) is det.
%
%   G lists every minimum set of conditions of h_s that rejects every negative example the greedy
%   reduction rejects while accepting every positive (the version space's general boundary, as far
%   as the smallest clauses go), best first by hg_preference/4: those keeping most of Hg's literals,
%   then by the standard order of their canonical literals. Hg must be a sub-list of Hs's body (the
%   same terms); each member of G is one too, in h_s's order. A negative that the conditions of h_s
%   cannot reject is left accepted. When the exact search would pass its budget, G is the greedy
%   h_g alone.
minimum_hgs(Hs, Hg, Negatives, Positives, G) :-
    Hs = clause(_, Body, _),
    hg_positions(Hg, Body, Old),
    numbered(Body, 1, IBody),
    include(indexed_condition, IBody, IConditions),
    pairs_keys(IConditions, Conditions),
    ord_intersection(Old, Conditions, Ps0),
    greedy_hg(Hs, Conditions, Ps0, Negatives, Positives, Greedy),
    exclude(accepts(Hs, Greedy), Negatives, Rejected),
    (   minimum_hg(Hs, Conditions, Old, Rejected, Positives, Greedy, Minimum)
    ->  true
    ;   Minimum = [Greedy]
    ),
    maplist(positions_of(Body), Minimum, G).

positions_of(Body, Positions, Literals) :-
    positions_literals(Positions, Body, Literals).

%!  specialise_hg(+Hs, +Hg, +Negatives, +Positives, -NewHg) is det.
%
%   NewHg is the first of minimum_hgs/5's G: a minimum set of conditions of h_s that rejects every
%   negative the greedy reduction rejects while accepting every positive, Hg deciding ties.
specialise_hg(Hs, Hg, Negatives, Positives, NewHg) :-
    minimum_hgs(Hs, Hg, Negatives, Positives, [NewHg|_]).

%   indexed_condition(+I-L): L is a condition.
indexed_condition(_-L) :-
    condition_literal(L).

%   positions_literals(+Positions, +Body, -Literals): Literals are Body's literals at Positions.
positions_literals(Positions, Body, Literals) :-
    maplist(body_literal(Body), Positions, Literals).

%   body_literal(+Body, +P, -L): L is the P-th literal of Body.
body_literal(Body, P, L) :-
    nth1(P, Body, L).

%   accepts(+Hs, +Positions, +Example): h_g made of Hs's literals at Positions covers Example.
accepts(clause(Head, Body, Types), Positions, Example) :-
    positions_literals(Positions, Body, Hg),
    covers(clause(Head, Hg, Types), Example).

%   rejected_count(+Hs, +Positions, +Examples, -N): N of Examples are rejected by that h_g.
rejected_count(Hs, Positions, Examples, N) :-
    exclude(accepts(Hs, Positions), Examples, Rejected),
    length(Rejected, N).

%   separates(+Hs, +Positives, +Negatives, +Positions): h_g made of the literals at Positions
%   rejects every one of Negatives and accepts every one of Positives.
separates(Hs, Positives, Negatives, Positions) :-
    \+ ( member(N, Negatives), accepts(Hs, Positions, N) ),
    forall(member(P, Positives), accepts(Hs, Positions, P)).

                 /*******************************
                 *      MINIMUM REDUCTION       *
                 *******************************/

%   The exact search goes by size: iterative deepening over the subsets of the conditions, smallest
%   first, so a unit that only rejects together, such as in_tube_side(Cube, Tube, Side) and
%   attached_side(Handle, Hook, Side), is found as a subset of two. Ties between minimum sets go to
%   the set that keeps the most literals of the given h_g, then to the smallest by the standard
%   order of its sorted literals written canonically (a head variable as v(I), its argument
%   position in the head; any other variable as t(Type)); h_s's order plays no part. The search
%   stops at exact_search_budget/1 candidate sets and then returns the greedy h_g.

%!  exact_search_budget(-Sets) is det.
%
%   The most candidate sets the exact search examines, summed over its sizes. With the 10 to 15
%   conditions of a tool-pose h_s this reaches every h_g of up to 4 literals; a size whose
%   subsets would exceed it is not started, and the greedy h_g is taken instead.
exact_search_budget(3000).

%   minimum_hg(+Hs, +Conditions, +Old, +Rejected, +Positives, +Greedy, -Minimum) is semidet:
%   Minimum lists the positions of every minimum set of Conditions that rejects the Rejected
%   negatives and accepts the Positives, best first by hg_preference/4; fails when the budget runs
%   out first. The greedy h_g, a solution, bounds the sizes searched.
minimum_hg(Hs, Conditions, Old, Rejected, Positives, Greedy, Minimum) :-
    exact_search_budget(Budget),
    length(Conditions, N),
    length(Greedy, Max),
    minimum_of_size(0, Max, N, Budget, Hs, Conditions, Rejected, Positives, Found),
    map_list_to_pairs(hg_preference(Hs, Old), Found, Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Minimum).

%   minimum_of_size(+K, +Max, +N, +Budget, +Hs, +Conditions, +Rejected, +Positives, -Found):
%   Found are the separating K-subsets of Conditions for the smallest K from K up to Max that
%   has any; fails when the subsets of a size would take the budget below zero.
minimum_of_size(K, Max, N, Budget, Hs, Conditions, Rejected, Positives, Found) :-
    K =< Max,
    binomial(N, K, Cost),
    Cost =< Budget,
    findall(S, ( subset_of_size(K, Conditions, S),
                 separates(Hs, Positives, Rejected, S) ), Found0),
    (   Found0 \== []
    ->  Found = Found0
    ;   K1 is K + 1,
        Budget1 is Budget - Cost,
        minimum_of_size(K1, Max, N, Budget1, Hs, Conditions, Rejected, Positives, Found)
    ).

%   subset_of_size(+K, +Set, -Subset): Subset is a K-element subset of the ordset Set, an ordset.
subset_of_size(0, _, []) :- !.
subset_of_size(K, [X|Xs], [X|S]) :-
    K1 is K - 1,
    subset_of_size(K1, Xs, S).
subset_of_size(K, [_|Xs], S) :-
    subset_of_size(K, Xs, S).

%   binomial(+N, +K, -C): C is N choose K (0 when K > N).
binomial(_, 0, 1) :- !.
binomial(N, K, 0) :- K > N, !.
binomial(N, K, C) :-
    N1 is N - 1,
    K1 is K - 1,
    binomial(N1, K1, C1),
    C is C1 * N // K.

%   hg_preference(+Hs, +Old, +Ps, -Key): Key orders the minimum sets Ps: the fewest of the Old
%   positions dropped, then the standard order of the canonical literals.
hg_preference(Hs, Old, Ps, k(Dropped, Canonical)) :-
    ord_subtract(Old, Ps, Lost),
    length(Lost, Dropped),
    Hs = clause(Head, Body, Types),
    positions_literals(Ps, Body, Literals),
    maplist(canonical_literal(Head, Types), Literals, Canonical0),
    msort(Canonical0, Canonical).

%   canonical_literal(+Head, +Types, +L, -C): C is L with each variable written by its role, not
%   its place: v(I) for the head's I-th argument, t(Type) for any other.
canonical_literal(Head, Types, L, C) :-
    Head =.. [_|HeadArgs],
    L =.. [P|Args],
    maplist(canonical_argument(HeadArgs, Types), Args, CArgs),
    C =.. [P|CArgs].

canonical_argument(HeadArgs, Types, A, C) :-
    (   nonvar(A)
    ->  C = A
    ;   nth1(I, HeadArgs, H),
        H == A
    ->  C = v(I)
    ;   type_of(A, Types, Type),
        C = t(Type)
    ).

                 /*******************************
                 *       GREEDY REDUCTION       *
                 *******************************/

%   The greedy reduction (the upper bound of the exact search, and its fallback) is set cover:
%   repeatedly add the condition that rejects the most still-accepted negatives while h_g still
%   accepts every positive; when no single one rejects any of them, the unit is a component of the
%   conditions (literals linked through variables other than the head's). Then a pruning pass drops
%   every literal h_g can lose without accepting a negative it rejected. It is irredundant but not
%   always of minimum size; its ties follow h_s order, which is why the exact search decides.

%   greedy_hg(+Hs, +Conditions, +Ps0, +Negatives, +Positives, -Ps): Ps are the positions of the
%   greedy h_g: Ps0 grown by the best steps of Conditions, then pruned.
greedy_hg(Hs, Conditions, Ps0, Negatives, Positives, Ps) :-
    grow_hg(Hs, Conditions, Ps0, Negatives, Positives, Ps1),
    prune_hg(Hs, Ps1, Negatives, Ps).

%   grow_hg(+Hs, +Conditions, +Ps0, +Negatives, +Positives, -Ps): Ps extends the h_g positions
%   Ps0, one best step of Conditions at a time, until no accepted negative can be rejected.
grow_hg(Hs, Conditions, Ps0, Negatives, Positives, Ps) :-
    include(accepts(Hs, Ps0), Negatives, Accepted),
    (   Accepted \== [],
        best_step(Hs, Conditions, Ps0, Accepted, Positives, Step)
    ->  ord_union(Ps0, Step, Ps1),
        grow_hg(Hs, Conditions, Ps1, Negatives, Positives, Ps)
    ;   Ps = Ps0
    ).

%   best_step(+Hs, +Conditions, +Ps0, +Accepted, +Positives, -Step): Step is the set of positions
%   to add to h_g: the single condition rejecting most of the Accepted negatives or, when no
%   single one rejects any, the best component; fails when neither rejects one.
best_step(Hs, Conditions, Ps0, Accepted, Positives, Step) :-
    ord_subtract(Conditions, Ps0, Free),
    maplist(singleton_set, Free, Singles),
    component_steps(Hs, Conditions, Ps0, Components),
    (   best_of(Singles, Hs, Ps0, Accepted, Positives, Step)
    ->  true
    ;   best_of(Components, Hs, Ps0, Accepted, Positives, Step)
    ).

%   singleton_set(+P, -Set): Set is [P].
singleton_set(P, [P]).

%   component_steps(+Hs, +Conditions, +Ps0, -Steps): Steps are the components of the Conditions
%   (positions of literals linked through non-head variables) less Ps0, those with two or more
%   positions left, in order of their first position.
component_steps(clause(Head, Body, _), Conditions, Ps0, Steps) :-
    term_variables(Head, HeadVars),
    positions_literals(Conditions, Body, Literals),
    maplist(non_head_variables(HeadVars), Literals, VarLists),
    pairs_keys_values(IVarLists, Conditions, VarLists),
    maplist(component(VarLists, IVarLists), IVarLists, Components0),
    sort(Components0, Components),
    maplist(ord_subtract_from(Ps0), Components, Left),
    include(two_or_more, Left, Steps).

%   non_head_variables(+HeadVars, +L, -Vars): Vars are L's variables that are not in HeadVars.
non_head_variables(HeadVars, L, Vars) :-
    term_variables(L, LVars),
    exclude(in_vars(HeadVars), LVars, Vars).

%   in_vars(+Vars, +V): V is one of Vars.
in_vars(Vars, V) :-
    eq_member(V, Vars).

%   component(+VarLists, +IVarLists, +I-Vars, -Component): Component is the ordset of I and the
%   positions of the literals sharing a non-head variable reachable from Vars, the non-head
%   variables of the literal at I.
component(VarLists, IVarLists, I-Vars, Component) :-
    reachable_variables(VarLists, Vars, Reached),
    include(shares_reached(Reached), IVarLists, Members),
    pairs_keys(Members, Positions),
    sort([I|Positions], Component).

%   shares_reached(+Reached, +P-LVars): the literal at P has one of the Reached variables.
shares_reached(Reached, _-LVars) :-
    shares_variable(LVars, Reached).

%   ord_subtract_from(+Remove, +Set, -Left): Left is Set without the elements of Remove.
ord_subtract_from(Remove, Set, Left) :-
    ord_subtract(Set, Remove, Left).

%   two_or_more(+List): List has at least two elements.
two_or_more([_, _|_]).

%   best_of(+Steps, +Hs, +Ps0, +Accepted, +Positives, -Best): Best is the first of the Steps that
%   keeps every positive accepted and rejects the most Accepted negatives, at least one.
best_of(Steps, Hs, Ps0, Accepted, Positives, Best) :-
    foldl(scored_step(Hs, Ps0, Accepted, Positives), Steps, Scored, []),
    pairs_keys(Scored, Gains),
    max_list(Gains, Max),
    Max > 0,
    memberchk(Max-Best, Scored).

%   scored_step(+Hs, +Ps0, +Accepted, +Positives, +Step, -Scored, ?Tail): Scored, ending in Tail,
%   holds Gain-Step when h_g with Step still accepts every positive, Gain being the number of
%   Accepted negatives it then rejects.
scored_step(Hs, Ps0, Accepted, Positives, Step, Scored, Tail) :-
    ord_union(Ps0, Step, Ps1),
    (   forall(member(P, Positives), accepts(Hs, Ps1, P))
    ->  rejected_count(Hs, Ps1, Accepted, Gain),
        Scored = [Gain-Step|Tail]
    ;   Scored = Tail
    ).

%   prune_hg(+Hs, +Ps0, +Negatives, -Ps): Ps is Ps0 less every position, tried from the last to
%   the first, whose removal would let h_g accept a negative it rejects.
prune_hg(Hs, Ps0, Negatives, Ps) :-
    rejected_count(Hs, Ps0, Negatives, R),
    reverse(Ps0, Candidates),
    foldl(prune_position(Hs, Negatives, R), Candidates, Ps0, Ps).

%   prune_position(+Hs, +Negatives, +R, +P, +Ps0, -Ps): Ps is Ps0 without P if h_g without it
%   still rejects R of the Negatives, else Ps0.
prune_position(Hs, Negatives, R, P, Ps0, Ps) :-
    ord_del_element(Ps0, P, Ps1),
    (   rejected_count(Hs, Ps1, Negatives, R)
    ->  Ps = Ps1
    ;   Ps = Ps0
    ).
