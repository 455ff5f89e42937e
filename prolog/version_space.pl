/*  version_space.pl -- the version space of tool use learning and the LGG that generalises it
    (Wicaksono & Sammut, section 5, Algorithm 2).

    The robot learns tool_pose(Handle, Hook, Cube, Tube) by trial and error. The hypothesis is a
    version space bounded by h_s, the most specific clause (initially the demonstration's
    preconditions), and its general boundary G, the most general clauses consistent with the
    examples (initially the one clause `true`): every minimum set of conditions of h_s that rejects
    the negatives while accepting the positives (hg_search.pl), so that no tie between equally small
    clauses is decided without evidence. A success generalises h_s by a typed, constrained least
    general generalisation (LGG) and G is found again over the new h_s; a failure specialises G.
    Clauses are as subsumption.pl describes them. Because each h_g of G shares h_s's variables, the
    two are kept in one term, version_space(Hs, G, Positives, Negatives), when they are stored or
    sent.
*/

:- module(version_space,
          [ init_version_space/2,       % +Demonstration, -VersionSpace
            update_version_space/4,     % +VersionSpace0, +Outcome, +Example, -VersionSpace
            lgg/3,                      % +Clause1, +Clause2, -Lgg
            initial_hs/2,               % +Demonstration, -Hs
            generalise/5,               % +Hs, +Hg, +Positive, -NewHs, -NewHg
            hg_clause/3,                % +Hs, +Hg, -HgClause
            hg_union/3,                 % +Hs, +G, -Hg
            portray_hypothesis/2,       % +Stream, +Clause
            hypothesis_variable_names/2 % +Clause, -Bindings
          ]).

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(occurs)).
:- use_module(subsumption, [reduce/4, hg_positions/3, type_of/3, numbered/3, shares_variable/2,
                            reachable_variables/3]).
:- use_module(hg_search, [minimum_hgs/5]).

                 /*******************************
                 *        VERSION SPACE         *
                 *******************************/

%!  init_version_space(+Demonstration, -VersionSpace) is semidet.
%
%   VersionSpace is version_space(Hs, G, Positives, Negatives) before any trial: h_s from the
%   demonstration, G = [[]] (the one h_g `true`), the demonstration the only positive, no negatives.
init_version_space(Demonstration, version_space(Hs, [[]], [Demonstration], [])) :-
    initial_hs(Demonstration, Hs).

%!  update_version_space(+VersionSpace0, +Outcome, +Example, -VersionSpace) is semidet.
%
%   VersionSpace is VersionSpace0 refined by a trial's Example with Outcome `positive` (h_s
%   generalised and G found anew over it, against all negatives: the literals G's clauses follow to
%   the new h_s come first among equally small ones) or `negative` (G specialised, its clauses
%   coming first); the example is appended to its list (Algorithm 2, lines 10-18).
update_version_space(version_space(Hs0, G0, Pos0, Neg), positive, Example,
                     version_space(Hs, G, Pos, Neg)) :-
    append(Pos0, [Example], Pos),
    hg_union(Hs0, G0, Hg0),
    generalise(Hs0, Hg0, Example, Hs, Followed),
    minimum_hgs(Hs, Followed, Neg, Pos, G).
update_version_space(version_space(Hs, G0, Pos, Neg0), negative, Example,
                     version_space(Hs, G, Pos, Neg)) :-
    append(Neg0, [Example], Neg),
    hg_union(Hs, G0, Hg0),
    minimum_hgs(Hs, Hg0, Neg, Pos, G).

%!  hg_union(+Hs, +G, -Hg) is det.
%
%   Hg holds every literal of h_s that a clause of G holds, in h_s's order: what a tool must satisfy
%   to satisfy every clause of G at once, under one substitution.
hg_union(clause(_, Body, _), G, Hg) :-
    include(in_some(G), Body, Hg).

in_some(G, Literal) :-
    member(Hg, G),
    member(L, Hg),
    L == Literal,
    !.

%!  hg_clause(+Hs, +Hg, -HgClause) is det.
%
%   HgClause is h_g as a clause: h_s's head and typing with body Hg.
hg_clause(clause(Head, _, Types), Hg, clause(Head, Hg, Types)).

                 /*******************************
                 *             LGG              *
                 *******************************/

%   Objects are never named in a hypothesis: in the LGG every pair of object terms becomes a
%   variable even when the two are the same constant (the head's pairs first, so the head reads
%   tool_pose(Handle, Hook, Cube, Tube)), and the same pair is always the same variable, which is
%   how a relation shared by the examples survives as a shared variable. Identical attribute values
%   stay constants, differing ones become a variable. So lgg(E, E) is E with its objects made
%   variables, which is the initial h_s. The LGG is
%   - typed: only literals of the same predicate and arity are paired, and a pair of literals is
%     dropped when two of their paired terms differ in type;
%   - constrained: it keeps only literals linked to the head (a literal is linked when it shares a
%     variable with the head or with a linked literal); a literal such as gripping(Tool), whose
%     objects the head does not reach, is dropped, as is a ground literal;
%   - reduced (subsumption:reduce/4) under typed theta-subsumption with the head fixed.

%!  lgg(+Clause1, +Clause2, -Lgg) is semidet.
%
%   Lgg is the typed, constrained, reduced least general generalisation of Clause1 and Clause2.
%   Fails when the heads differ in predicate or in the types of their arguments.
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

%   object_type(+Type): Type is the type of an object (cube, tube, tool, handle, hook, ...), not of
%   an attribute value.
object_type(Type) :-
    Type \== value,
    Type \= value(_).

%   table_types(+S, -Types): Types types every generalised term of the table S.
table_types([], []).
table_types([m(_, _, G, Type)|S], [G-Type|Types]) :-
    table_types(S, Types).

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

%   clause_terms(+Head, +Body, -Terms): Terms are the distinct (==) arguments of Head and of the
%   literals of Body, in order of first occurrence.
clause_terms(Head, Body, Terms) :-
    maplist(literal_args, [Head|Body], ArgLists),
    append(ArgLists, Args),
    list_to_set(Args, Terms).

%   literal_args(+Literal, -Args): Args are Literal's arguments.
literal_args(Literal, Args) :-
    Literal =.. [_|Args].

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
                 *        GENERALISATION        *
                 *******************************/

%!  generalise(+Hs, +Hg, +Positive, -NewHs, -NewHg) is semidet.
%
%   NewHs is the LGG of h_s with the positive example; NewHg is h_g following it. Each h_s literal
%   remembers which literals of the old h_s it generalises (a literal folded away by the reduction
%   hands its origins to its image), and NewHg is the literals of NewHs that generalise literals of
%   Hg (a sub-list of Hs's body), in NewHs's order: an h_g literal whose generalisation was dropped
%   is dropped too. Fails when the heads do not generalise.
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

%   list_conj(+Literals, -Conjunction): Conjunction is the non-empty list Literals as a ','/2 term.
list_conj([L], L) :- !.
list_conj([L|Ls], (L, C)) :-
    list_conj(Ls, C).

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
