/*  subsumption.pl -- typed theta-subsumption of clauses: coverage, clause reduction, and the ranking
    of tools by a version space (Wicaksono & Sammut, section 5).

    A clause, hypothesis or example alike, is the term clause(Head, Body, Types):
    - Head is a literal, tool_pose(Handle, Hook, Cube, Tube) in this task: nothing in the ILP core
      (this module, version_space.pl, hg_search.pl) knows a literal by name but for the placement
      literals of vocabulary.pl.
    - Body is a list of literals, in the order a clause is printed in.
    - Types is the clause's typing (see type_of/3). It rides inside the clause so that a variable
      keeps its type through copying.
    An example is a ground clause: its head holds the trial's objects and its body the literals
    true before the tool action about them. Arguments are constants or variables; a compound
    argument is treated as one opaque constant. h_g is a list of literals that is a sub-list of
    h_s's body: the same terms, sharing h_s's variables ([] is `true`).

    Everything is deterministic: lists keep their given order, ties are broken by position or by
    the standard order of terms, and no result depends on hashing or variable addresses.
*/

:- module(subsumption,
          [ covers/2,                   % +Clause, +Example
            count_covered/3,            % +Hs, +Example, -N
            match_hypothesis/5,         % +Hs, +Hg, +Example, -Score, -Unmatched
            rank_tools/4,               % +Hs, +Hg, +Candidates, -Ranked
            reduce/4,                   % +Head, +Tagged0, +Types, -Tagged
            hg_positions/3,             % +Hg, +Body, -Positions
            % the clause utilities version_space.pl and hg_search.pl share
            type_of/3,                  % +Term, +Types, -Type
            numbered/3,                 % +List, +I0, -Pairs
            eq_member/2,                % +X, +List
            shares_variable/2,          % +Vars1, +Vars2
            reachable_variables/3       % +VarLists, +Vars0, -Vars
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).

                 /*******************************
                 *            TYPES             *
                 *******************************/

%!  type_of(+Term, +Types, -Type) is det.
%
%   Type is Term's type in the typing Types, a list of Term-Type pairs. An example lists its
%   objects, e.g. [tool_1_handle-handle, tool_1_hook_1-hook, cube-cube, tube-tube, tool_1-tool]. A
%   term the typing does not list is an attribute value (left, back, deep, ...) of type `value`; a
%   typing may give attributes a kind, as `left-value(side)`, which both restricts their pairing in
%   the LGG and names the variables that generalise them (Side). A hypothesis lists every one of its
%   variables and every typed constant it kept.
type_of(Term, Types, Type) :-
    (   member(T-Ty, Types),
        T == Term
    ->  Type = Ty
    ;   Type = value
    ).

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

                 /*******************************
                 *        LIST UTILITIES        *
                 *******************************/

%!  eq_member(+X, +List) is semidet.
%
%   X is identical (==) to an element of List.
eq_member(X, [Y|Ys]) :-
    (   X == Y
    ->  true
    ;   eq_member(X, Ys)
    ).

%!  shares_variable(+Vars1, +Vars2) is semidet.
%
%   Some variable is in both lists.
shares_variable(Vars1, Vars2) :-
    member(V, Vars1),
    eq_member(V, Vars2),
    !.

%!  numbered(+List, +I0, -Pairs) is det.
%
%   Pairs is List with each element keyed by its position, from I0.
numbered([], _, []).
numbered([X|Xs], I, [I-X|Pairs]) :-
    I1 is I + 1,
    numbered(Xs, I1, Pairs).

%!  reachable_variables(+VarLists, +Vars0, -Vars) is det.
%
%   Vars are Vars0 and every variable reachable from them through the variable lists (one per
%   literal) that share a variable.
reachable_variables(VarLists, Vars0, Vars) :-
    (   member(LVars, VarLists),
        shares_variable(LVars, Vars0),
        member(V, LVars),
        \+ eq_member(V, Vars0)
    ->  reachable_variables(VarLists, [V|Vars0], Vars)
    ;   Vars = Vars0
    ).

                 /*******************************
                 *          REDUCTION           *
                 *******************************/

%!  reduce(+Head, +Tagged0, +Types, -Tagged) is det.
%
%   Tagged is the body Tagged0, a list of Origins-Literal, reduced under typed theta-subsumption
%   with Head fixed: while some literal L has a substitution theta that maps the body into the body
%   without L, the body is replaced by its image under theta (a subset; a body linked to the head
%   stays linked). This removes duplicates and literals made redundant by more specific ones
%   (touching(Hook, Cube, X) beside touching(Hook, Cube, back)); the result is the unique reduced
%   form. Literals are tried from the last to the first, so a duplicate keeps its first place. Each
%   kept literal carries the origins (an ordset) of all the literals mapped onto it.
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

%   Coverage is typed theta-subsumption with the head bound first. The matcher splits the literals
%   into components that share no unbound variable, solves each on its own, and within one branches
%   first on the literal with the fewest matches, so the cost stays linear in the usual case where
%   the head binding leaves few free variables. A cover that may leave literals out (count_covered/3,
%   match_hypothesis/5) is exact, not greedy: the largest number of literals matched under ONE
%   consistent substitution of the non-head variables, by exhaustive search over the matches and
%   omissions of each literal (of a component, not of the whole clause).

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

%!  count_covered(+Hs, +Example, -N) is semidet.
%
%   N is the largest number of h_s's body literals that the ground Example satisfies under one
%   well-typed substitution, with the head bound first (exact, see COVERAGE). Fails when the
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

%!  hg_positions(+Hg, +Body, -Positions) is det.
%
%   Positions is the ordset of the positions in Body of the literals of Hg; throws a domain error
%   when a literal of Hg is not (==) in Body.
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
