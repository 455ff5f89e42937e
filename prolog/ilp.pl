/*  ilp.pl -- the ILP core of tool use learning (Wicaksono & Sammut, section 5, Algorithm 2).

    The robot learns tool_pose(Handle, Hook, Cube, Tube) by trial and error. The hypothesis is a
    version space bounded by h_s, the most specific clause (initially the demonstration's
    preconditions), and h_g, the most general one (initially `true`). A success generalises h_s by a
    typed, constrained least general generalisation (LGG); a failure specialises h_g by
    negative-based reduction: h_g gains literals of h_s that the failed trial lacked. Tools are
    ranked by that version space: a candidate must satisfy all of h_g and as much of h_s as it can.

    REPRESENTATION
    A clause, hypothesis or example alike, is the term

        clause(Head, Body, Types)

    - Head is the literal tool_pose(Handle, Hook, Cube, Tube) (any predicate works: nothing here
      knows a literal's name, but for the placement literals world.pl names, see DESIGN).
    - Body is a list of literals. Its order is the order of the demonstration's preconditions
      (standard order, learner.pl sorts states) and the order a clause is printed in.
    - Types is the clause's typing, a list of Term-Type pairs. An example lists its objects, e.g.
      [tool_1_handle-handle, tool_1_hook_1-hook, cube-cube, tube-tube, tool_1-tool]. A term the
      typing does not list is an attribute value (left, back, deep, ...) of type `value`; a typing
      may give attributes a kind, as `left-value(side)`, which both restricts their pairing in the
      LGG and names the variables that generalise them (Side). A hypothesis lists every one of its
      variables and every typed constant it kept. The typing rides inside the clause so that a
      variable keeps its type through copying.
    An example is a ground clause: its head holds the trial's objects and its body the literals
    true before the tool action about them. Arguments are constants or variables; a compound
    argument is treated as one opaque constant.

    h_g is a list of literals that is a sub-list of h_s's body: the SAME terms, sharing h_s's
    variables ("variable alignment"); [] means `true`. hg_clause/3 makes it a clause. Because h_g
    shares variables with h_s, keep the two in one term (the version_space/4 below does) when you
    store or send them.

    DESIGN
    - Objects are never named in a hypothesis: in the LGG every pair of object terms becomes a
      variable even when the two are the same constant (the head's pairs first, so the head reads
      tool_pose(Handle, Hook, Cube, Tube)), and the same pair is always the same variable, which is
      how a relation shared by the examples survives as a shared variable. Identical attribute
      values stay constants, differing ones become a variable. So lgg(E, E) is E with its objects
      made variables, which is the initial h_s.
    - Typed: only literals of the same predicate and arity are paired, and a pair of literals is
      dropped when two of their paired terms differ in type.
    - Constrained: the LGG keeps only literals linked to the head (a literal is linked when it
      shares a variable with the head or with a linked literal); a literal such as
      gripping(Tool), whose objects the head does not reach, is dropped, as is a ground literal.
      The result is then reduced under typed theta-subsumption with the head fixed: while some
      literal L has a substitution theta that maps the body into the body without L, the body is
      replaced by its image under theta (a subset, still linked). This removes duplicates and
      literals made redundant by more specific ones (touching(Hook, Cube, X) beside
      touching(Hook, Cube, back)); the result is the unique reduced form. Literals are tried from
      the last to the first, so a duplicate keeps its first place.
    - h_g follows h_s: each h_s literal remembers which literals of the old h_s it generalises
      (a literal folded away by the reduction hands its origins to its image). After a
      generalisation, h_g is the new h_s literals that generalise old h_g literals; an h_g literal
      whose generalisation was dropped is dropped too. The followed h_g may accept a negative
      again, so update_version_space/4 re-runs the reduction after every success.
    - Conditions and placement. h_s holds two kinds of literals: conditions (structural and
      relational literals and the cube's situation: attached_end, narrower, in_tube_side, ...),
      which hold or not when a tool is chosen, and placement literals
      (vocabulary:tool_placement_literal/1: touching/3, in_free_space/2, away_from/2), which the
      constraint solver makes true by moving the tool. h_g is reduced over the conditions only:
      a placement literal is never added to h_g, even when it alone would reject a negative (the
      solver's failure to reach a placement is no evidence about the tool). Placement literals
      stay in h_s, where the solver finds them, and count in the ranking like any other.
    - Negative-based reduction finds a minimum h_g: the fewest conditions of h_s that reject
      every negative the greedy reduction below rejects, while accepting every positive. It is
      an exact search by size (iterative deepening over the subsets of the conditions, smallest
      first), so a unit that only rejects together, such as in_tube_side(Cube, Tube, Side) and
      attached_side(Handle, Hook, Side), is found as a subset of two. Ties between minimum sets
      go to the set that keeps the most literals of the given h_g, then to the smallest by the
      standard order of its sorted literals written canonically (a head variable as v(I), its
      argument position in the head; any other variable as t(Type)); h_s's order plays no part.
      The search stops at exact_search_budget/1 candidate sets and then returns the greedy h_g.
    - The greedy reduction (the upper bound of the search, and its fallback) is set cover:
      repeatedly add the condition that rejects the most still-accepted negatives while h_g
      still accepts every positive; when no single one rejects any of them, the unit is a
      component of the conditions (literals linked through variables other than the head's).
      Then a pruning pass drops every literal h_g can lose without accepting a negative it
      rejected. It is irredundant but not always of minimum size; its ties follow h_s order,
      which is why the exact search decides. A negative that the conditions of h_s cannot
      reject is left accepted.
    - Coverage is typed theta-subsumption with the head bound first. The matcher splits the
      literals into components that share no unbound variable, solves each on its own, and
      within one branches first on the literal with the fewest matches, so the cost stays
      linear in the usual case where the head binding leaves few free variables.
      count_covered/3 is exact, not greedy: the largest number of h_s literals matched under ONE
      consistent substitution of the non-head variables, by exhaustive search over the matches
      and omissions of each literal (of a component, not of the whole clause).
    - Everything is deterministic: lists keep their given order, ties are broken by position or
      by the standard order of terms, and no result depends on hashing or variable addresses.
*/

:- module(ilp,
          [ lgg/3,                      % +Clause1, +Clause2, -Lgg
            initial_hs/2,               % +Demonstration, -Hs
            generalise/5,               % +Hs, +Hg, +Positive, -NewHs, -NewHg
            specialise_hg/5,            % +Hs, +Hg, +Negatives, +Positives, -NewHg
            hg_clause/3,                % +Hs, +Hg, -HgClause
            covers/2,                   % +Clause, +Example
            count_covered/3,            % +Hs, +Example, -N
            match_hypothesis/5,         % +Hs, +Hg, +Example, -Score, -Unmatched
            rank_tools/4,               % +Hs, +Hg, +Candidates, -Ranked
            condition_literal/1,        % +Literal
            init_version_space/2,       % +Demonstration, -VersionSpace
            update_version_space/4,     % +VersionSpace0, +Outcome, +Example, -VersionSpace
            portray_hypothesis/2,       % +Stream, +Clause
            hypothesis_variable_names/2 % +Clause, -Bindings
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(occurs)).
:- use_module(vocabulary, [tool_placement_literal/1]).

                 /*******************************
                 *            TYPES             *
                 *******************************/

%   type_of(+Term, +Types, -Type): Type is Term's type in the typing Types; a term the typing
%   does not list is an untyped attribute value, of type `value`.
type_of(Term, Types, Type) :-
    (   member(T-Ty, Types),
        T == Term
    ->  Type = Ty
    ;   Type = value
    ).

%   object_type(+Type): Type is the type of an object (cube, tube, tool, handle, hook, ...), not of
%   an attribute value.
object_type(Type) :-
    Type \== value,
    Type \= value(_).

%   typed_variables(+Types, -VarTypes): VarTypes are the pairs of Types whose term is a variable.
typed_variables([], []).
typed_variables([T-Ty|Types], VarTypes) :-
    (   var(T)
    ->  VarTypes = [T-Ty|VarTypes1]
    ;   VarTypes = VarTypes1
    ),
    typed_variables(Types, VarTypes1).

%   well_typed(+VarTypes, +Types): every variable of VarTypes that is bound is bound to a term of
%   its type in the typing Types.
well_typed([], _).
well_typed([V-Ty|VarTypes], Types) :-
    (   var(V)
    ->  true
    ;   type_of(V, Types, Ty)
    ),
    well_typed(VarTypes, Types).

%   restrict_types(+Terms, +Types0, -Types): Types types the Terms: each variable, and each
%   constant that Types0 gives a type other than `value`.
restrict_types([], _, []).
restrict_types([T|Ts], Types0, Types) :-
    type_of(T, Types0, Ty),
    (   ( var(T) ; Ty \== value )
    ->  Types = [T-Ty|Types1]
    ;   Types = Types1
    ),
    restrict_types(Ts, Types0, Types1).

                 /*******************************
                 *        LIST UTILITIES        *
                 *******************************/

%   eq_member(+X, +List): X is identical (==) to an element of List.
eq_member(X, [Y|Ys]) :-
    (   X == Y
    ->  true
    ;   eq_member(X, Ys)
    ).

%   shares_variable(+Vars1, +Vars2): some variable is in both lists.
shares_variable(Vars1, Vars2) :-
    member(V, Vars1),
    eq_member(V, Vars2),
    !.

%   numbered(+List, +I0, -Pairs): Pairs is List with each element keyed by its position, from I0.
numbered([], _, []).
numbered([X|Xs], I, [I-X|Pairs]) :-
    I1 is I + 1,
    numbered(Xs, I1, Pairs).

%   clause_terms(+Head, +Body, -Terms): Terms are the distinct (==) arguments of Head and of the
%   literals of Body, in order of first occurrence.
clause_terms(Head, Body, Terms) :-
    maplist(literal_args, [Head|Body], ArgLists),
    append(ArgLists, Args),
    list_to_set(Args, Terms).

%   literal_args(+Literal, -Args): Args are Literal's arguments.
literal_args(Literal, Args) :-
    Literal =.. [_|Args].

%   list_conj(+Literals, -Conjunction): Conjunction is the non-empty list Literals as a ','/2 term.
list_conj([L], L) :- !.
list_conj([L|Ls], (L, C)) :-
    list_conj(Ls, C).

                 /*******************************
                 *             LGG              *
                 *******************************/

%!  lgg(+Clause1, +Clause2, -Lgg) is semidet.
%
%   Lgg is the typed, constrained, reduced least general generalisation of Clause1 and Clause2
%   (see DESIGN). Fails when the heads differ in predicate or in the types of their arguments.
lgg(Clause1, Clause2, Lgg) :-
    lgg_tracked(Clause1, Clause2, Lgg, _).

%!  initial_hs(+Demonstration, -Hs) is semidet.
%
%   Hs is the first h_s: the demonstration's preconditions with its objects made variables,
%   linked and reduced, i.e. the LGG of the demonstration with itself.
initial_hs(Demonstration, Hs) :-
    lgg(Demonstration, Demonstration, Hs).

%   lgg_tracked(+Clause1, +Clause2, -Lgg, -Origins): as lgg/3; Origins holds, for each body
%   literal of Lgg in order, the ordset of positions of the Clause1 body literals it generalises.
lgg_tracked(clause(H1, B1, T1), clause(H2, B2, T2), clause(H, B, T), Origins) :-
    lgg_literal(H1, H2, T1-T2, [], S0, H),
    numbered(B1, 1, IB1),
    lgg_body(IB1, B2, T1-T2, S0, S, Tagged0),
    table_types(S, Types0),
    linked_literals(H, Tagged0, Tagged1),
    reduce(H, Tagged1, Types0, Tagged),
    pairs_keys_values(Tagged, Origins, B),
    clause_terms(H, B, Terms),
    restrict_types(Terms, Types0, T).

%   lgg_body(+IndexedBody1, +Body2, +Typings, +S0, -S, -Tagged): Tagged are the LGGs [I]-L of
%   every pair of a literal of Body1 (at position I) and a literal of Body2 that generalise, in
%   that order; S0/S is the table of generalised term pairs (see lgg_term/6).
lgg_body([], _, _, S, S, []).
lgg_body([I-L1|IB1], B2, Typings, S0, S, Tagged) :-
    lgg_partners(B2, I, L1, Typings, S0, S1, Tagged, Tagged1),
    lgg_body(IB1, B2, Typings, S1, S, Tagged1).

%   lgg_partners(+Body2, +I, +L1, +Typings, +S0, -S, -Tagged, ?Tail): Tagged, ending in Tail, are
%   the LGGs [I]-L of L1 with each literal of Body2 it generalises with.
lgg_partners([], _, _, _, S, S, Tagged, Tagged).
lgg_partners([L2|B2], I, L1, Typings, S0, S, Tagged0, Tagged) :-
    (   lgg_literal(L1, L2, Typings, S0, S1, L)
    ->  Tagged0 = [[I]-L|Tagged1]
    ;   S1 = S0,
        Tagged0 = Tagged1
    ),
    lgg_partners(B2, I, L1, Typings, S1, S, Tagged1, Tagged).

%   lgg_literal(+L1, +L2, +Typings, +S0, -S, -L): L is the LGG of literals L1 and L2, which have
%   the same predicate and arity and pairwise equal argument types; fails otherwise.
lgg_literal(L1, L2, Typings, S0, S, L) :-
    L1 =.. [P|As1],
    L2 =.. [P|As2],
    same_length(As1, As2),
    foldl(lgg_arg(Typings), As1, As2, Gs, S0, S),
    L =.. [P|Gs].

%   lgg_arg(+Typings, +A, +B, -G, +S0, -S): G generalises argument A with argument B (foldl form).
lgg_arg(Typings, A, B, G, S0, S) :-
    lgg_term(A, B, Typings, S0, S, G).

%   lgg_term(+A, +B, +T1-T2, +S0, -S, -G): G generalises term A (typed by T1) with term B (typed
%   by T2). S0/S is the table of pairs m(A, B, G, Type) seen so far: a pair seen before gets its
%   old G, so the same pair is always the same variable. Fails when A and B differ in type.
lgg_term(A, B, T1-T2, S0, S, G) :-
    (   member(m(A0, B0, G0, _), S0),
        A0 == A,
        B0 == B
    ->  G = G0,
        S = S0
    ;   type_of(A, T1, Type),
        type_of(B, T2, Type),
        generalised_term(A, B, Type, G),
        S = [m(A, B, G, Type)|S0]
    ).

%   generalised_term(+A, +B, +Type, -G): G is A when A and B are the same attribute value;
%   otherwise (objects, or different terms) G is left a fresh variable.
generalised_term(A, B, Type, G) :-
    (   A == B,
        \+ object_type(Type)
    ->  G = A
    ;   true
    ).

%   table_types(+S, -Types): Types types every generalised term of the table S.
table_types([], []).
table_types([m(_, _, G, Type)|S], [G-Type|Types]) :-
    table_types(S, Types).

                 /*******************************
                 *          REDUCTION           *
                 *******************************/

%   linked_literals(+Head, +Tagged0, -Tagged): Tagged are the literals O-L of Tagged0 linked to
%   Head: L shares a variable with Head or with a linked literal.
linked_literals(Head, Tagged0, Tagged) :-
    term_variables(Head, HeadVars),
    pairs_values(Tagged0, Literals),
    maplist(term_variables, Literals, VarLists),
    reachable_variables(VarLists, HeadVars, Linked),
    include(tagged_mentions(Linked), Tagged0, Tagged).

%   tagged_mentions(+Vars, +O-L): literal L has a variable of Vars.
tagged_mentions(Vars, _-L) :-
    term_variables(L, LVars),
    shares_variable(LVars, Vars).

%   reachable_variables(+VarLists, +Vars0, -Vars): Vars are Vars0 and every variable reachable
%   from them through the variable lists (one per literal) that share a variable.
reachable_variables(VarLists, Vars0, Vars) :-
    (   member(LVars, VarLists),
        shares_variable(LVars, Vars0),
        member(V, LVars),
        \+ eq_member(V, Vars0)
    ->  reachable_variables(VarLists, [V|Vars0], Vars)
    ;   Vars = Vars0
    ).

%   reduce(+Head, +Tagged0, +Types, -Tagged): Tagged is the body Tagged0 (a list of O-L) reduced
%   under typed theta-subsumption with Head fixed (see DESIGN).
reduce(Head, Tagged0, Types, Tagged) :-
    length(Tagged0, N),
    (   between(1, N, J),
        K is N + 1 - J,
        fold_literal(Head, Tagged0, Types, K, Tagged1)
    ->  reduce(Head, Tagged1, Types, Tagged)
    ;   Tagged = Tagged0
    ).

%   fold_literal(+Head, +Tagged0, +Types, +K, -Tagged): the K-th literal of Tagged0 is redundant:
%   a substitution theta maps the whole body into the body without it; Tagged is the image of
%   the body under theta, each kept literal carrying the origins of all literals mapped onto it.
fold_literal(Head, Tagged0, Types, K, Tagged) :-
    nth1(K, Tagged0, _, Rest),
    pairs_values(Tagged0, Body),
    pairs_values(Rest, RestBody),
    theta_map(clause(Head, Body, Types), clause(Head, RestBody, Types), Map),
    pairs_keys(Tagged0, Origins),
    image(Rest, 1, Map, Origins, Tagged).

%   image(+Rest, +J, +Map, +Origins, -Tagged): Tagged are the literals of Rest (positions from J)
%   that Map hits, each with the union of the Origins of the positions Map sends to it.
image([], _, _, _, []).
image([_-L|Rest], J, Map, Origins, Tagged) :-
    preimage_origins(Map, J, Origins, Os),
    (   Os == []
    ->  Tagged = Tagged1
    ;   Tagged = [Os-L|Tagged1]
    ),
    J1 is J + 1,
    image(Rest, J1, Map, Origins, Tagged1).

%   preimage_origins(+Map, +J, +Origins, -Os): Os is the union of the origins of every position
%   I with I-J in Map.
preimage_origins([], _, _, []).
preimage_origins([I-J0|Map], J, Origins, Os) :-
    preimage_origins(Map, J, Origins, Os1),
    (   J0 == J
    ->  nth1(I, Origins, O),
        ord_union(O, Os1, Os)
    ;   Os = Os1
    ).

                 /*******************************
                 *          COVERAGE            *
                 *******************************/

%   bind_head(+General, +Specific, -GeneralBody, -SpecificBody, -VarTypes, -SpecificTypes):
%   GeneralBody is a copy of General's body whose head has been bound, well typed, to Specific's
%   head; SpecificBody/SpecificTypes are a copy of Specific's body/typing with its variables
%   frozen to constants, so that matching cannot bind them; VarTypes types the copy's variables.
bind_head(clause(HG, BG, TG), clause(HS, BS, TS), BP, BT, VarTypes, TT) :-
    copy_term(HG-BG-TG, HP-BP-TP),
    copy_term(HS-BS-TS, HT-BT-TT),
    numbervars(HT-BT-TT, 0, _),
    typed_variables(TP, VarTypes),
    HP = HT,
    well_typed(VarTypes, TT).

%   In the matcher a pattern literal is lit(Flag, I, L): the literal L at position I of the
%   general clause's body, mandatory (Flag = must) or optional (Flag = may).

%   theta_map(+General, +Specific, -Map) is semidet: General theta-subsumes Specific by a
%   well-typed substitution that maps General's head onto Specific's; Map pairs each position
%   of General's body with the position of the Specific literal it maps to (the first match
%   found).
theta_map(clause(Head, Body, Types), Specific, Map) :-
    numbered(Body, 1, IBody),
    maplist(pattern_literal(must), IBody, Lits),
    best_cover(clause(Head, Lits, Types), Specific, _, Map).

%   pattern_literal(+Flag, +I-L, -Lit): Lit is the pattern literal lit(Flag, I, L).
pattern_literal(Flag, I-L, lit(Flag, I, L)).

%   best_cover(+Pattern, +Specific, -Score, -Map) is semidet: Pattern is a clause whose body is
%   pattern literals; Score is the largest number of them that map into Specific's body under
%   one well-typed substitution that binds the head first and maps every `must` literal; Map
%   holds the positions I-J of the first such match. Fails when there is none.
best_cover(Pattern, Specific, Score, Map) :-
    bind_head(Pattern, Specific, Lits, Body, VarTypes, Types),
    numbered(Body, 1, Target),
    cover(Lits, Target, VarTypes, Types, Score, Map).

%   cover(+Lits, +Target, +VarTypes, +Types, -Score, -Map): Score and Map are the best cover of
%   the pattern literals Lits in the frozen, indexed Target. Lits are split into components
%   that share no unbound variable; each is solved once, on its own, and the scores added.
cover(Lits, Target, VarTypes, Types, Score, Map) :-
    lit_components(Lits, Components),
    foldl(cover_component(Target, VarTypes, Types), Components, 0-[], Score-Map).

%   cover_component(+Target, +VarTypes, +Types, +Component, +S0-M0, -S-M): S-M adds the best
%   cover of Component to S0-M0 (foldl form); fails when Component has none.
cover_component(Target, VarTypes, Types, Component, S0-M0, S-M) :-
    once(component_cover(Component, Target, VarTypes, Types, S1, M1)),
    S is S0 + S1,
    append(M0, M1, M).

%   component_cover(+Lits, +Target, +VarTypes, +Types, -Score, -Map): a cover of one component,
%   the best one first. A literal with no match under the current bindings is left out (or, if
%   mandatory, fails the cover); of the others, the one with the fewest matches is branched on
%   (first fail). When all are mandatory the first success is the best; otherwise every branch
%   is scored and the first of the highest is taken.
component_cover(Lits, Target, VarTypes, Types, Score, Map) :-
    maplist(lit_matches(Target, VarTypes, Types), Lits, Matches),
    pairs_keys_values(Pairs, Matches, Lits),
    \+ ( member(P, Pairs), dead_must(P) ),
    exclude(no_match, Pairs, Live),
    (   Live == []
    ->  Score = 0,
        Map = []
    ;   pairs_keys_values(Live, LiveMatches, LiveLits),
        fewest(LiveMatches, K),
        nth1(K, LiveMatches, Js),
        nth1(K, LiveLits, Lit, Rest),
        (   all_must(LiveLits)
        ->  branch_cover(Lit, Js, Rest, Target, VarTypes, Types, Score, Map)
        ;   findall(S-M, branch_cover(Lit, Js, Rest, Target, VarTypes, Types, S, M), Options),
            best_option(Options, Score-Map)
        )
    ).

%   lit_matches(+Target, +VarTypes, +Types, +Lit, -Js): Js are the positions of the Target
%   literals that Lit's literal can map to now, well typed.
lit_matches(Target, VarTypes, Types, lit(_, _, L), Js) :-
    findall(J, ( member(J-T, Target), \+ \+ ( L = T, well_typed(VarTypes, Types) ) ), Js).

%   dead_must(+Js-Lit): Lit is mandatory and has no match.
dead_must([]-lit(must, _, _)).

%   no_match(+Js-Lit): Lit has no match.
no_match([]-_).

%   fewest(+Matches, -K): K is the position of the first shortest list of Matches.
fewest(Matches, K) :-
    maplist(length, Matches, Lengths),
    min_list(Lengths, Min),
    once(nth1(K, Lengths, Min)).

%   all_must(+Lits): every one of the pattern literals Lits is mandatory.
all_must(Lits) :-
    \+ memberchk(lit(may, _, _), Lits).

%   branch_cover(+Lit, +Js, +Rest, +Target, +VarTypes, +Types, -Score, -Map): Lit maps to the
%   Target literal at one of Js and Rest is covered after that, or Lit is optional and Rest is
%   covered without it. Nondeterministic, the matches in order first.
branch_cover(lit(_, I, L), Js, Rest, Target, VarTypes, Types, Score, [I-J|Map]) :-
    member(J, Js),
    memberchk(J-L, Target),
    well_typed(VarTypes, Types),
    cover(Rest, Target, VarTypes, Types, Score0, Map),
    Score is Score0 + 1.
branch_cover(lit(may, _, _), _, Rest, Target, VarTypes, Types, Score, Map) :-
    cover(Rest, Target, VarTypes, Types, Score, Map).

%   best_option(+Options, -Best): Best is the first Score-Map of Options with the highest Score.
best_option(Options, Max-Map) :-
    pairs_keys(Options, Scores),
    max_list(Scores, Max),
    memberchk(Max-Map, Options).

%   lit_components(+Lits, -Components): Components partition the pattern literals Lits into
%   groups linked by shared (unbound) variables, in order of their first literal.
lit_components([], []).
lit_components([Lit|Lits], [[Lit|In]|Components]) :-
    lit_variables(Lit, Vars),
    maplist(lit_variables, Lits, VarLists),
    reachable_variables(VarLists, Vars, Reached),
    partition(lit_shares(Reached), Lits, In, Out),
    lit_components(Out, Components).

%   lit_variables(+Lit, -Vars): Vars are the unbound variables of a pattern literal.
lit_variables(lit(_, _, L), Vars) :-
    term_variables(L, Vars).

%   lit_shares(+Vars, +Lit): the pattern literal Lit has a variable of Vars.
lit_shares(Vars, Lit) :-
    lit_variables(Lit, LVars),
    shares_variable(LVars, Vars).

%!  covers(+Clause, +Example) is semidet.
%
%   Clause theta-subsumes Example: with Clause's head bound to Example's head, a well-typed
%   substitution of the remaining variables maps every body literal of Clause into Example's body.
covers(Clause, Example) :-
    theta_map(Clause, Example, _).

%!  hg_clause(+Hs, +Hg, -HgClause) is det.
%
%   HgClause is h_g as a clause: h_s's head and typing with body Hg.
hg_clause(clause(Head, _, Types), Hg, clause(Head, Hg, Types)).

%!  count_covered(+Hs, +Example, -N) is semidet.
%
%   N is the largest number of h_s's body literals that the ground Example satisfies under one
%   well-typed substitution, with the head bound first (exact, see DESIGN). Fails when the
%   heads do not bind.
count_covered(clause(Head, Body, Types), Example, N) :-
    numbered(Body, 1, IBody),
    maplist(pattern_literal(may), IBody, Lits),
    best_cover(clause(Head, Lits, Types), Example, N, _).

                 /*******************************
                 *        TOOL RANKING          *
                 *******************************/

%!  match_hypothesis(+Hs, +Hg, +Example, -Score, -Unmatched) is semidet.
%
%   The ground Example satisfies all of h_g (a sub-list of Hs's body); Score is the largest
%   number of h_s's body literals it satisfies along with h_g under one substitution, and
%   Unmatched are the h_s literals (the same terms, in h_s's order) that the first such
%   substitution leaves unmatched. Fails when Example does not satisfy h_g.
match_hypothesis(Hs, Hg, Example, Score, Unmatched) :-
    Hs = clause(Head, Body, Types),
    hg_positions(Hg, Body, Positions),
    numbered(Body, 1, IBody),
    maplist(position_flag(Positions), IBody, Lits),
    best_cover(clause(Head, Lits, Types), Example, Score, Map),
    pairs_keys(Map, Matched),
    exclude(matched_at(Matched), IBody, Left),
    pairs_values(Left, Unmatched).

%   matched_at(+Matched, +I-L): position I is one of Matched.
matched_at(Matched, I-_) :-
    memberchk(I, Matched).

%!  rank_tools(+Hs, +Hg, +Candidates, -Ranked) is det.
%
%   Ranked are the Candidates (ground examples, one per tool and hook) that satisfy all of h_g,
%   as Score-Candidate, Score as for match_hypothesis/5; best first, ties by the standard order
%   of the candidate's head (its tool and hook ids), then by input order. Candidates failing
%   h_g are left out.
rank_tools(Hs, Hg, Candidates, Ranked) :-
    numbered(Candidates, 1, ICandidates),
    foldl(rank_key(Hs, Hg), ICandidates, Keyed, []),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Ranked).

%   position_flag(+Positions, +I-L, -Lit): Lit is the pattern literal of L, mandatory when its
%   position I is one of h_g's.
position_flag(Positions, I-L, lit(Flag, I, L)) :-
    (   ord_memberchk(I, Positions)
    ->  Flag = must
    ;   Flag = may
    ).

%   rank_key(+Hs, +Hg, +I-Candidate, -Keyed, ?Tail): Keyed, ending in Tail, holds the sort key
%   k(-Score, Head, I) of Candidate with Score-Candidate, when Candidate satisfies h_g.
rank_key(Hs, Hg, I-Candidate, Keyed, Tail) :-
    (   match_hypothesis(Hs, Hg, Candidate, Score, _)
    ->  Candidate = clause(Head, _, _),
        NegScore is -Score,
        Keyed = [k(NegScore, Head, I)-(Score-Candidate)|Tail]
    ;   Keyed = Tail
    ).

%!  condition_literal(+Literal) is semidet.
%
%   Literal is a condition, not a placement literal (see DESIGN): h_g is made of conditions.
condition_literal(Literal) :-
    \+ tool_placement_literal(Literal).

                 /*******************************
                 *  NEGATIVE-BASED REDUCTION    *
                 *******************************/

%!  specialise_hg(+Hs, +Hg, +Negatives, +Positives, -NewHg) is det.
%
%   NewHg is a minimum set of conditions of h_s that rejects every negative example the
%   conditions can reject while accepting every positive, Hg deciding ties (see DESIGN). Hg
%   must be a sub-list of Hs's body (the same terms); NewHg is one too, in h_s's order.
specialise_hg(Hs, Hg, Negatives, Positives, NewHg) :-
    Hs = clause(_, Body, _),
    hg_positions(Hg, Body, Old),
    numbered(Body, 1, IBody),
    include(indexed_condition, IBody, IConditions),
    pairs_keys(IConditions, Conditions),
    ord_intersection(Old, Conditions, Ps0),
    greedy_hg(Hs, Conditions, Ps0, Negatives, Positives, Greedy),
    exclude(accepts(Hs, Greedy), Negatives, Rejected),
    (   minimum_hg(Hs, Conditions, Old, Rejected, Positives, Greedy, Ps)
    ->  true
    ;   Ps = Greedy
    ),
    positions_literals(Ps, Body, NewHg).

%   indexed_condition(+I-L): L is a condition.
indexed_condition(_-L) :-
    condition_literal(L).

%   hg_positions(+Hg, +Body, -Positions): Positions is the ordset of the positions in Body of the
%   literals of Hg; throws a domain error when a literal of Hg is not (==) in Body.
hg_positions(Hg, Body, Positions) :-
    numbered(Body, 1, IBody),
    maplist(literal_position(IBody, Hg), Hg, Ps),
    sort(Ps, Positions).

%   literal_position(+IBody, +Hg, +L, -P): P is the first position of L in the indexed body IBody.
literal_position(IBody, Hg, L, P) :-
    (   member(P-L0, IBody),
        L0 == L
    ->  true
    ;   domain_error(hg_sublist_of_hs_body, Hg)
    ).

%   positions_literals(+Positions, +Body, -Literals): Literals are Body's literals at Positions.
positions_literals(Positions, Body, Literals) :-
    maplist(body_literal(Body), Positions, Literals).

%   body_literal(+Body, +P, -L): L is the P-th literal of Body.
body_literal(Body, P, L) :-
    nth1(P, Body, L).

%   accepts(+Hs, +Positions, +Example): h_g made of Hs's literals at Positions covers Example.
accepts(Hs, Positions, Example) :-
    Hs = clause(_, Body, _),
    positions_literals(Positions, Body, Hg),
    hg_clause(Hs, Hg, HgClause),
    covers(HgClause, Example).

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
                 *    MINIMUM REDUCTION         *
                 *******************************/

%!  exact_search_budget(-Sets) is det.
%
%   The most candidate sets the exact search examines, summed over its sizes. With the 10 to 15
%   conditions of a tool-pose h_s this reaches every h_g of up to 4 literals; a size whose
%   subsets would exceed it is not started, and the greedy h_g is taken instead.
exact_search_budget(3000).

%   minimum_hg(+Hs, +Conditions, +Old, +Rejected, +Positives, +Greedy, -Ps) is semidet: Ps are
%   the positions of a minimum set of Conditions that rejects the Rejected negatives and accepts
%   the Positives, the best by hg_preference/4; fails when the budget runs out first. The
%   greedy h_g, a solution, bounds the sizes searched.
minimum_hg(Hs, Conditions, Old, Rejected, Positives, Greedy, Ps) :-
    exact_search_budget(Budget),
    length(Conditions, N),
    length(Greedy, Max),
    minimum_of_size(0, Max, N, Budget, Hs, Conditions, Rejected, Positives, Found),
    map_list_to_pairs(hg_preference(Hs, Old), Found, Keyed),
    keysort(Keyed, [_-Ps|_]).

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

%   hg_preference(+Hs, +Old, +Ps, -Key): Key orders the minimum sets Ps (see DESIGN): the fewest
%   of the Old positions dropped, then the standard order of the canonical literals.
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
                 *      GREEDY REDUCTION        *
                 *******************************/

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

                 /*******************************
                 *        GENERALISATION        *
                 *******************************/

%!  generalise(+Hs, +Hg, +Positive, -NewHs, -NewHg) is semidet.
%
%   NewHs is the LGG of h_s with the positive example; NewHg is h_g following it: the literals of
%   NewHs that generalise literals of Hg (a sub-list of Hs's body), in NewHs's order. Fails when
%   the heads do not generalise.
generalise(Hs, Hg, Positive, NewHs, NewHg) :-
    Hs = clause(_, Body, _),
    hg_positions(Hg, Body, Positions),
    lgg_tracked(Hs, Positive, NewHs, Origins),
    NewHs = clause(_, NewBody, _),
    pairs_keys_values(Tagged, Origins, NewBody),
    include(origin_in(Positions), Tagged, Followers),
    pairs_values(Followers, NewHg).

%   origin_in(+Positions, +Origins-L): L generalises a literal at one of Positions.
origin_in(Positions, Origins-_) :-
    ord_intersect(Origins, Positions).

                 /*******************************
                 *        VERSION SPACE         *
                 *******************************/

%!  init_version_space(+Demonstration, -VersionSpace) is semidet.
%
%   VersionSpace is version_space(Hs, Hg, Positives, Negatives) before any trial: h_s from the
%   demonstration, h_g = [] (true), the demonstration the only positive, no negatives.
init_version_space(Demonstration, version_space(Hs, [], [Demonstration], [])) :-
    initial_hs(Demonstration, Hs).

%!  update_version_space(+VersionSpace0, +Outcome, +Example, -VersionSpace) is semidet.
%
%   VersionSpace is VersionSpace0 refined by a trial's Example with Outcome `positive` (h_s
%   generalised, h_g following, then re-specialised against all negatives) or `negative` (h_g
%   specialised); the example is appended to its list (Algorithm 2, lines 10-18).
update_version_space(version_space(Hs0, Hg0, Pos0, Neg), positive, Example,
                     version_space(Hs, Hg, Pos, Neg)) :-
    append(Pos0, [Example], Pos),
    generalise(Hs0, Hg0, Example, Hs, Hg1),
    specialise_hg(Hs, Hg1, Neg, Pos, Hg).
update_version_space(version_space(Hs, Hg0, Pos, Neg0), negative, Example,
                     version_space(Hs, Hg, Pos, Neg)) :-
    append(Neg0, [Example], Neg),
    specialise_hg(Hs, Hg0, Neg, Pos, Hg).

                 /*******************************
                 *          PRINTING            *
                 *******************************/

%!  portray_hypothesis(+Stream, +Clause) is det.
%
%   Writes Clause to Stream as a Prolog clause, `Head :- Body.` (or `Head.` for an empty body),
%   with the variable names of hypothesis_variable_names/2.
portray_hypothesis(Stream, Clause) :-
    Clause = clause(Head, Body, _),
    hypothesis_variable_names(Clause, Bindings),
    clause_term(Head, Body, Term),
    portray_clause(Stream, Term, [variable_names(Bindings)]).

%   clause_term(+Head, +Body, -Term): Term is the Prolog clause with Head and the literal list Body.
clause_term(Head, [], Head) :- !.
clause_term(Head, Body, (Head :- Conj)) :-
    list_conj(Body, Conj).

%!  hypothesis_variable_names(+Clause, -Bindings) is det.
%
%   Bindings are Name=Var for Clause's variables in order of first occurrence (head first): Name
%   comes from the variable's type (handle -> Handle, value(side) -> Side, free_space ->
%   FreeSpace, untyped -> Value), numbered from 2 when taken (Hook, Hook2), and begins with `_`
%   when the variable occurs only once, so that the printed clause loads without warnings.
hypothesis_variable_names(clause(Head, Body, Types), Bindings) :-
    term_variables(Head-Body, Vars),
    foldl(variable_name(Head-Body, Types), Vars, Bindings, [], _).

%   variable_name(+Term, +Types, +V, -Name=V, +Used0, -Used): Name is V's name, unique in Used0.
variable_name(Term, Types, V, Name=V, Used0, [Unique|Used0]) :-
    type_of(V, Types, Type),
    type_word(Type, Word),
    camel_case(Word, Base),
    unique_name(Base, Used0, 1, Unique),
    occurrences_of_var(V, Term, Count),
    (   Count =:= 1
    ->  atom_concat('_', Unique, Name)
    ;   Name = Unique
    ).

%   type_word(+Type, -Word): Word names variables of Type: the kind of an attribute value(Kind),
%   else the type itself.
type_word(value(Kind), Kind) :- !.
type_word(Type, Type).

%   camel_case(+Word, -Name): Name is Word's `_`-separated parts, each capitalised, joined.
camel_case(Word, Name) :-
    atomic_list_concat(Parts, '_', Word),
    maplist(capitalise, Parts, Caps),
    atomic_list_concat(Caps, Name).

%   capitalise(+Part, -Cap): Cap is Part with its first letter in upper case.
capitalise(Part, Cap) :-
    (   sub_atom(Part, 0, 1, _, First)
    ->  upcase_atom(First, Up),
        sub_atom(Part, 1, _, 0, Tail),
        atom_concat(Up, Tail, Cap)
    ;   Cap = Part
    ).

%   unique_name(+Base, +Used, +N, -Name): Name is Base (N = 1) or Base followed by the first
%   number from 2 that makes it not in Used.
unique_name(Base, Used, N, Name) :-
    (   N =:= 1
    ->  Candidate = Base
    ;   atom_concat(Base, N, Candidate)
    ),
    (   memberchk(Candidate, Used)
    ->  N1 is N + 1,
        unique_name(Base, Used, N1, Name)
    ;   Name = Candidate
    ).
