/*  learner.pl -- from observed abstract states to the examples of the ILP core (version_space.pl,
    subsumption.pl, hg_search.pl), and from the version space to the experiments of Algorithm 2.

    A trace is the list of abstract states the robot observed during a trial, each a list of ground
    literals (world:abstract_state/2), in time order. A state may come in any order (the translator
    sorts by name, not by Prolog's standard order): every predicate here that takes a state sorts it
    first, so set operations, examples and candidates do not depend on the order it came in.

    - Nothing here names a task: the task (task.pl) is an argument where its goal, its place or its
      action models are needed, and everything else follows from the examples.
    - The demonstration is segmented by explaining each change between consecutive states by the
      effects of an action the robot already knows (known_action/2: the actions of Table 1 whose
      model does not depend on the tool_pose hypothesis, find_tool, grip_tool, move_tool_away and
      ungrip_tool). The change that achieves the task's goal (in the tube task, the cube out of the
      tube) matches none: it is the new tool action, and the literals true just before it are its
      preconditions.
    - An example is clause(tool_pose(Handle, Hook, Cube, Place), Body, Types) (subsumption.pl): Body
      is the literals of a state about the tool's handle in one grasp (world.pl: the Handle object of
      the end the hand takes), one of its hooks, the cube and the task's place (the tube) only (type
      literals left out: they are the typing), in standard order; Types types every object and gives
      each attribute value its kind (side, end, depth).
    - A candidate is one way to try a tool: use(Tool, Handle, Hook), a tool in one of its two grasps
      with one of its hooks, with its example.
    - The version space is version_space(Hs, G, Positives, Negatives) (version_space.pl): G is its
      general boundary, every equally small h_g consistent with the examples. A candidate satisfies
      G when it satisfies every clause of it.
    - An experiment's hypothesis is the conditions of the clauses of G its candidate satisfies (what
      must hold before the tool is placed) with h_s's placement literals (where the tool must be put:
      the constraint solver's goal).
    - Experiments test the version space (Mitchell; Brown & Sammut). The Python loop offers
      configurations, each Config-Candidates: Config a ground term naming where the cube would be,
      Candidates from candidates/2 on the state predicted for it; the first is the current one.
      A candidate that satisfies a clause of G but violates conditions of h_s (those its best
      substitution, match_hypothesis/5's, leaves unmatched) tests them: a success generalises them
      away, a failure puts one in G. A candidate that satisfies some clauses of G and not others is
      such a test too: it tells them apart. choose_experiment/6 picks, by the longest run of
      consecutive successes so far and K:
        exploit               the paper's selection in the current configuration: all of G, most
                              of h_s (select_tool/4), until a run of K successes has been seen;
        test                  from then on, the test that violates the fewest conditions (one
                              gives clean credit), in the current configuration if it can, then
                              the earliest option, then by tool, grasp and hook. Before then, a
                              test in the current configuration that scores as high as the
                              exploit choice (no loss: the paper's ranking is indifferent between
                              them), and any test when the current configuration has no untried
                              candidate left. A failed test does not send learning back to
                              exploiting: it only made G more specific;
        beyond_version_space  no untried candidate of the current configuration satisfies G, and
                              no test is due: the candidate that covers most of h_s. This is how a
                              success in a new situation (the cube against the other wall) is
                              found, which no test can find: G rejects every candidate there.
      converged/2 says when h_s and G agree on every candidate offered (and no candidate tells the
      clauses of G apart), untested/3 why each condition of h_s left out of G cannot be tested.
    - Everything here is pure: the version space is an argument; nothing is asserted.
*/
:- module(learner, [
    known_action/2,
    tool_action_preconditions/3,
    tool_action_model/3,
    example/7,
    candidates/3,
    experiment_hypothesis/3,
    general_hypothesis/2,
    select_tool/4,
    choose_experiment/6,
    converged/2,
    untested/3,
    hypothesis_text/2,
    write_hypothesis_file/3,
    read_hypothesis_file/2
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(ordsets)).
:- use_module(actions).
:- use_module(vocabulary, [tool_placement_literal/1, type_literal/1, value_kind/2]).
:- use_module(version_space, [hg_clause/3, hg_union/3, portray_hypothesis/2, hypothesis_variable_names/2]).
:- use_module(subsumption, [match_hypothesis/5, rank_tools/4]).
:- use_module(hg_search, [condition_literal/1]).
:- use_module(task, [task_goal/2, task_pending/4, task_place/2]).

%!  known_action(+Task, ?Name) is nondet.
%   The robot's background knowledge before learning: the actions of Task whose model does not depend on
%   the tool_pose hypothesis (actions:uses_tool_pose/2).
known_action(Task, Name) :-
    action_name(Task, Name),
    \+ uses_tool_pose(Task, Name).

%!  tool_action_preconditions(+Task, +Trace, -Before) is semidet.
%   Before is the state just before the first change of Trace that makes Task's goal true and that no
%   known action explains.
tool_action_preconditions(Task, Trace, Before) :-
    tool_action_model(Task, Trace, action(_, Before, _, _)).

%!  tool_action_model(+Task, +Trace, -Action) is semidet.
%   The new action the demonstration shows: Action = action(tool_action, Pre, Add, Delete) for the first
%   change of Trace that makes Task's goal true and that no known action explains; Pre is the state before
%   it, Add and Delete what the change added and removed, all sorted.
tool_action_model(Task, Trace, Action) :-
    task_goal(Task, Goal),
    maplist(sort, Trace, States),
    new_action(States, Task-Goal, Action).

new_action([Before, After|_], Task-Goal, action(tool_action, Before, Added, Deleted)) :-
    memberchk(Goal, After),
    \+ memberchk(Goal, Before),
    \+ explained(Task, Before, After, Goal),
    !,
    ord_subtract(After, Before, Added),
    ord_subtract(Before, After, Deleted).
new_action([_|States], Goal, Action) :-
    new_action(States, Goal, Action).

% explained(+Task, +Before, +After, +Goal): a known action that makes Goal true accounts for the change from
% Before to After, two sorted states: its add effects appear and its delete effects vanish. Only the
% effects are matched: some preconditions (above_tool/1) are not perceived. An action that does not
% add Goal explains none of it (a pull that also left the tool apart from the cube looks like
% move_tool_away's effects, and still takes the cube out).
explained(Task, Before, After, Goal) :-
    ord_subtract(After, Before, Added),
    ord_subtract(Before, After, Deleted),
    known_action(Task, Name),
    default_tool_pose_hypothesis(Task, Any),    % the known actions do not use the hypothesis
    action(Task, Any, Action, _, Add, Delete, _),
    functor(Action, Name, _),
    Add \== [],
    subset_of(Add, Added),
    memberchk(Goal, Add),
    forall(member(Pattern, Delete), \+ ( member(L, Before), \+ memberchk(L, Deleted), L = Pattern )),
    !.

subset_of([], _).
subset_of([L|Ls], State) :-
    member(L, State),
    subset_of(Ls, State).

%!  example(+Task, +State, +Tool, +Handle, +Hook, -Example, -Found) is det.
%   Example is the ground clause for Tool used in the grasp of its Handle with Hook in State (Found =
%   true), its body in standard order, or Found = false when State has no cube and no place of Task (the
%   task still to do for them, or else any), or Handle or Hook is not a part of Tool.
example(Task, State0, Tool, Handle, Hook, clause(tool_pose(Handle, Hook, Cube, Place), Body, Types), true) :-
    sort(State0, State),
    memberchk(handle(Tool, Handle), State),
    memberchk(hook(Tool, Hook), State),
    task_place(Task, PlaceKind),
    (   task_pending(Task, Cube, Place, Pending), all_in(Pending, State)
    ->  true
    ;   PlaceType =.. [PlaceKind, Place],
        memberchk(cube(Cube), State), memberchk(PlaceType, State)
    ),
    !,
    include(about([Handle, Hook, Cube, Place]), State, Body),
    Types0 = [Handle-handle, Hook-hook, Cube-cube, Place-PlaceKind, Tool-tool],
    findall(V-value(Kind), (member(L, Body), arg(_, L, V), value_kind(V, Kind)), Values),
    sort(Values, Kinds),
    append(Types0, Kinds, Types).
example(_, _, _, _, _, none, false).

% all_in(Literals, State): each of Literals is one of State, under one binding.
all_in([], _).
all_in([L|Ls], State) :-
    member(L, State),
    all_in(Ls, State).

% about(Objects, Literal): Literal is not a type literal and is about Objects only.
about(Objects, Literal) :-
    \+ type_literal(Literal),
    compound(Literal),
    forall(arg(_, Literal, A), ( memberchk(A, Objects) ; value_kind(A, _) )).


%!  candidates(+Task, +State, -Candidates) is det.
%   One use(Tool, Handle, Hook)-Example per tool, grasp (the Handle object of each end the hand may
%   take) and hook of State, in standard order: the ways the robot could try a tool for Task. A tool the
%   gripper cannot hold (no graspable/1 in State) is none: trying it would teach nothing of the tool pose,
%   so it is never an example.
candidates(Task, State0, Candidates) :-
    sort(State0, State),
    findall(use(Tool, Handle, Hook),
            ( member(tool(Tool), State), memberchk(graspable(Tool), State),
              member(handle(Tool, Handle), State), member(hook(Tool, Hook), State) ),
            Uses),
    findall(Use-Example,
            ( member(Use, Uses), Use = use(Tool, Handle, Hook),
              example(Task, State, Tool, Handle, Hook, Example, true) ),
            Candidates).

%!  experiment_hypothesis(+VersionSpace, +Example, -Hypothesis) is det.
%   The tool_pose clause an experiment with the candidate Example runs with, as [Head|Body]: the
%   conditions of every clause of G that Example satisfies (what the version space says must hold; none
%   for a candidate beyond the version space) and h_s's placement literals about the head's objects
%   (where to put the tool).
experiment_hypothesis(version_space(Hs, G, _, _), Example, Hypothesis) :-
    include(satisfied_by(Hs, Example), G, Accepting),
    hypothesis_of(Hs, Accepting, Hypothesis).

%!  general_hypothesis(+VersionSpace, -Hypothesis) is det.
%   The tool_pose clause the version space asks of a tool, as [Head|Body]: the conditions of every clause of
%   G, and h_s's placement literals about the head's objects.
general_hypothesis(version_space(Hs, G, _, _), Hypothesis) :-
    hypothesis_of(Hs, G, Hypothesis).

hypothesis_of(Hs, Clauses, [Head|Body]) :-
    Hs = clause(Head, HsBody, _),
    hg_union(Hs, Clauses, Conditions),
    include(placement_of(Head), HsBody, Placement),
    append(Conditions, Placement, Body).

% satisfied_by(+Hs, +Example, +Hg): the candidate Example satisfies the clause Hg of G.
satisfied_by(Hs, Example, Hg) :-
    match_hypothesis(Hs, Hg, Example, _, _).

% placement_of(Head, Literal): Literal places the tool pose's own objects (the head's), so the solver
% can make it a numeric goal.
placement_of(Head, Literal) :-
    tool_placement_literal(Literal),
    term_variables(Head, HeadVariables),
    term_variables(Literal, Variables),
    forall(member(V, Variables), ( member(H, HeadVariables), H == V )).

%!  select_tool(+VersionSpace, +Candidates, +Tried, -Choice) is semidet.
%   The paper's tool selection: of the Candidates (Use-Example, candidates/2) whose use is not in Tried
%   (those that already failed in this configuration), the one that satisfies every clause of G and
%   most of h_s (subsumption:rank_tools/4): Choice = choice(Use, Example, Score, exploit). When none
%   satisfies G, the version space has no tool to offer, and the experiment tests the candidate that
%   covers most of h_s: How = beyond_version_space. Fails when no candidate is left.
select_tool(version_space(Hs, G, _, _), Candidates, Tried, choice(Use, Example, Score, How)) :-
    exclude(tried(Tried), Candidates, Fresh),
    pairs_values(Fresh, Examples),
    hg_union(Hs, G, Hg),
    (   rank_tools(Hs, Hg, Examples, [Score-Example|_])
    ->  How = exploit
    ;   rank_tools(Hs, [], Examples, [Score-Example|_]),
        How = beyond_version_space
    ),
    memberchk(Use-Example, Fresh).

tried(Tried, Use-_) :-
    memberchk(Use, Tried).

%!  choose_experiment(+VersionSpace, +Options, +Tried, +Successes, +K, -Experiment) is semidet.
%   The next experiment of Algorithm 2 (see the module comment). Options is a non-empty list of
%   Config-Candidates, the current configuration first; Tried lists Config-Use for each candidate that
%   failed (or could not be carried out) in Config; Successes is the longest run of consecutive
%   successes so far, and tests are due once it reaches K.
%   Experiment = experiment(Config, Use, Example, Score, How, Tested): How is exploit, test or
%   beyond_version_space; Score is the candidate's h_s score (match_hypothesis/5, with the clauses of G
%   it satisfies unless How = beyond_version_space); Tested are the texts of the conditions of h_s it
%   violates, written with h_s's variable names, e.g. "attached_end(Handle, Hook, back)".
%   When the current configuration has no untried candidate left, the best test of any configuration is
%   taken, whatever K. Fails when neither is left.
choose_experiment(VS, Options, Tried, Successes, K, Experiment) :-
    VS = version_space(Hs, G, _, _),
    Options = [Here-HereCandidates|_],
    tests(Hs, G, Options, Tried, Tests),
    Experiment = experiment(Config, Use, Example, Score, How, Tested),
    findall(U, member(Here-U, Tried), TriedHere),
    (   Successes >= K,
        Tests = [test(Config, Use, Example, Score, Tested)|_]
    ->  How = test
    ;   select_tool(VS, HereCandidates, TriedHere, choice(U0, E0, S0, How0))
    ->  (   How0 == exploit,
            member(test(Here, Use, Example, S0, Tested), Tests)
        ->  Config = Here, Score = S0, How = test
        ;   % an exploit violates nothing (it would be a test at no loss), a candidate beyond
            % the version space may violate G's conditions too
            Config = Here, Use = U0, Example = E0, Score = S0, How = How0,
            violated_conditions(Hs, [[]], E0, Violated),
            literal_texts(Hs, Violated, Tested)
        )
    ;   Tests = [test(Config, Use, Example, Score, Tested)|_],
        How = test
    ).

% tests(+Hs, +G, +Options, +Tried, -Tests): every untried candidate of the Options that satisfies a
% clause of G and violates a condition of h_s, as test(Config, Use, Example, Score, Tested), Tested the
% texts of the violated conditions; best first: fewest violated conditions, then the earliest option,
% then by use (tool, handle, hook). A candidate that satisfies some clauses of G and not others tells
% them apart: it violates a condition of each clause it does not satisfy.
tests(Hs, G, Options, Tried, Tests) :-
    findall(k(N, I, Use)-test(Config, Use, Example, Score, Tested),
            ( nth1(I, Options, Config-Candidates),
              member(Use-Example, Candidates),
              \+ memberchk(Config-Use, Tried),
              violated_conditions(Hs, G, Example, Score, Violated),
              length(Violated, N),
              N > 0,
              literal_texts(Hs, Violated, Tested) ),
            Keyed),
    keysort(Keyed, Sorted),
    pairs_values(Sorted, Tests).

% violated_conditions(+Hs, +G, +Example, -Score, -Violated): Example satisfies some clauses of G;
% Violated are the conditions of h_s that its best substitution with all of those clauses leaves
% unmatched, Score the h_s literals it matches. Fails if Example satisfies no clause of G.
violated_conditions(Hs, G, Example, Score, Violated) :-
    include(satisfied_by(Hs, Example), G, [A|As]),
    hg_union(Hs, [A|As], Hg),
    match_hypothesis(Hs, Hg, Example, Score, Unmatched),
    include(condition_literal, Unmatched, Violated).

% violated_conditions(+Hs, +G, +Example, -Violated): as violated_conditions/5, [] when Example satisfies
% no clause of G.
violated_conditions(Hs, G, Example, Violated) :-
    (   violated_conditions(Hs, G, Example, _, Found)
    ->  Violated = Found
    ;   Violated = []
    ).

%!  converged(+VersionSpace, +Options) is semidet.
%   h_s and G agree on every candidate of every option (Config-Candidates, as for choose_experiment/6):
%   none satisfies a clause of G while violating a condition of h_s. Then no candidate at hand tells
%   the clauses of G apart either.
converged(version_space(Hs, G, _, _), Options) :-
    \+ ( member(_-Candidates, Options),
         member(_-E, Candidates),
         violated_conditions(Hs, G, E, [_|_]) ).

%!  untested(+VersionSpace, +Options, -Untested) is det.
%   For each condition of h_s in no clause of G, untested(Text, Reason): Reason is
%   no_candidate_violates (every candidate of the Options satisfies it) or
%   violating_it_also_violates_hg (the candidates that violate it, under the substitution that covers
%   most of h_s, all fail G).
untested(version_space(Hs, G, _, _), Options, Untested) :-
    findall(E, ( member(_-Candidates, Options), member(_-E, Candidates) ), Examples),
    Hs = clause(_, Body, _),
    hg_union(Hs, G, Hg),
    include(open_condition(Hg), Body, Open),
    maplist(untested_condition(Hs, Examples), Open, Untested).

% open_condition(+Hg, +L): L is a condition of h_s that h_g leaves out.
open_condition(Hg, L) :-
    condition_literal(L),
    \+ ( member(G, Hg), G == L ).

untested_condition(Hs, Examples, L, untested(Text, Reason)) :-
    (   member(E, Examples),
        match_hypothesis(Hs, [], E, _, Unmatched),
        member(U, Unmatched),
        U == L
    ->  Reason = violating_it_also_violates_hg
    ;   Reason = no_candidate_violates
    ),
    literal_texts(Hs, [L], [Text]).

% literal_texts(+Hs, +Literals, -Texts): each literal of h_s written with h_s's variable names.
literal_texts(Hs, Literals, Texts) :-
    hypothesis_variable_names(Hs, Bindings),
    maplist(literal_text(Bindings), Literals, Texts).

literal_text(Bindings, Literal, Text) :-
    with_output_to(string(Text),
                   write_term(Literal, [variable_names(Bindings), quoted(true), spacing(next_argument)])).

%!  hypothesis_text(+Clause, -Text) is det.
%   Text is Clause written as readable Prolog.
hypothesis_text(Clause, Text) :-
    with_output_to(string(Text), portray_hypothesis(current_output, Clause)).

%!  write_hypothesis_file(+File, +VersionSpace, +Comment) is det.
%   Writes the learned hypothesis: h_s as the tool_pose clause, each clause of G as a tool_pose_general
%   clause, all readable, and the version space's bounds with their typing as one learned/2 fact, which
%   read_hypothesis_file/2 reads back (G sharing h_s's variables).
write_hypothesis_file(File, version_space(Hs, G, _, _), Comment) :-
    Hs = clause(Head, Body, Types),
    Head =.. [_|Args],
    General =.. [tool_pose_general|Args],
    hypothesis_variable_names(Hs, Bindings),
    length(G, N),
    setup_call_cleanup(
        open(File, write, Out),
        ( format(Out, "% ~w~n~n", [Comment]),
          format(Out, "% h_s, the most specific hypothesis: the tool_pose clause.~n", []),
          portray_hypothesis(Out, Hs),
          (   N =:= 1
          ->  format(Out, "~n% h_g, the most general hypothesis: what every tool that works must satisfy.~n", [])
          ;   format(Out, "~n% G, the most general hypotheses: ~d clauses, equally small, that the examples do not~n\c
                          % tell apart; a tool that works must satisfy one of them.~n", [N])
          ),
          forall(member(Hg, G), portray_hypothesis(Out, clause(General, Hg, Types))),
          format(Out, "~n% Both bounds with their typing, as tooluse evaluate reads them.~n", []),
          portray_clause(Out, learned(clause(Head, Body, Types), G), [variable_names(Bindings)])
        ),
        close(Out)).

%!  read_hypothesis_file(+File, -VersionSpace) is det.
%   The version space of a file write_hypothesis_file/3 wrote (no examples), or an error naming the file.
%   A file of one h_g, learned(Hs, Hg) with Hg a list of literals, is read as G = [Hg].
read_hypothesis_file(File, version_space(Hs, G, [], [])) :-
    setup_call_cleanup(open(File, read, In), read_learned(In, File, Hs, Bound), close(In)),
    (   Bound = [First|_], \+ is_list(First)
    ->  G = [Bound]
    ;   Bound == []
    ->  G = [[]]
    ;   G = Bound
    ).

read_learned(In, File, Hs, Hg) :-
    read_term(In, Term, []),
    (   Term == end_of_file
    ->  existence_error(learned_hypothesis, File)
    ;   Term = learned(Hs, Hg)
    ->  true
    ;   read_learned(In, File, Hs, Hg)
    ).
