/*  learner.pl -- from observed abstract states to the examples of the ILP core (ilp.pl), and from
    the version space to the experiments of Algorithm 2.

    A trace is the list of abstract states the robot observed during a trial, each a sorted list of
    ground literals (world:abstract_state/1), in time order.

    - The demonstration is segmented by explaining each change between consecutive states by the
      effects of an action the robot already knows (known_action/1: the actions of Table 1 that do
      not use a tool, find_tool, grip_tool, move_tool_away, ungrip_tool). The change that achieves
      the task (the cube out of the tube) matches none: it is the new tool action, and the literals
      true just before it are its preconditions.
    - An example is clause(tool_pose(Handle, Hook, Cube, Tube), Body, Types) (ilp.pl): Body is the
      literals of a state about the tool's handle, one of its hooks, the cube and the tube only (type
      literals left out: they are the typing), in the state's order; Types types every object and
      gives each attribute value its kind (side, end, depth).
    - An experiment's hypothesis is h_g's conditions (what must hold before the tool is placed) with
      h_s's placement literals (where the tool must be put: the constraint solver's goal).
*/
:- module(learner, [
    known_action/1,
    tool_action_preconditions/3,
    tool_action_model/3,
    example/5,
    candidates/2,
    experiment_hypothesis/3,
    select_tool/4,
    hypothesis_text/2,
    write_hypothesis_file/3,
    read_hypothesis_file/2
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(ordsets)).
:- use_module(actions).
:- use_module(vocabulary, [tool_placement_literal/1, type_literal/1, value_kind/2]).
:- use_module(ilp).

%!  known_action(?Name) is nondet.
%   The robot's background knowledge before learning: the actions that do not use the tool.
known_action(find_tool).
known_action(grip_tool).
known_action(move_tool_away).
known_action(ungrip_tool).

%!  tool_action_preconditions(+Trace, +Goal, -Before) is semidet.
%   Before is the state just before the first change of Trace that makes Goal true and that no known
%   action explains.
tool_action_preconditions(Trace, Goal, Before) :-
    tool_action_model(Trace, Goal, action(_, Before, _, _)).

%!  tool_action_model(+Trace, +Goal, -Action) is semidet.
%   The new action the demonstration shows: Action = action(tool_action, Pre, Add, Delete) for the first
%   change of Trace that makes Goal true and that no known action explains; Pre is the state before it,
%   Add and Delete what the change added and removed.
tool_action_model([Before, After|_], Goal, action(tool_action, Before, Added, Deleted)) :-
    memberchk(Goal, After),
    \+ memberchk(Goal, Before),
    \+ explained(Before, After),
    !,
    ord_subtract(After, Before, Added),
    ord_subtract(Before, After, Deleted).
tool_action_model([_|Trace], Goal, Action) :-
    tool_action_model(Trace, Goal, Action).

% explained(Before, After): a known action's add effects appear, and its delete effects vanish, in
% the change from Before to After. Only the effects are matched: some preconditions (above_tool/1)
% are not perceived.
explained(Before, After) :-
    ord_subtract(After, Before, Added),
    ord_subtract(Before, After, Deleted),
    known_action(Name),
    action(Action, _, Add, Delete, _),
    functor(Action, Name, _),
    Add \== [],
    subset_of(Add, Added),
    forall(member(Pattern, Delete), \+ ( member(L, Before), \+ memberchk(L, Deleted), L = Pattern )),
    !.

subset_of([], _).
subset_of([L|Ls], State) :-
    member(L, State),
    subset_of(Ls, State).

%!  example(+State, +Tool, +Hook, -Example, -Found) is det.
%   Example is the ground clause for Tool used with Hook in State (Found = true), or Found = false
%   when State has no cube in a tube, or Hook is not a hook of Tool.
example(State, Tool, Hook, clause(tool_pose(Handle, Hook, Cube, Tube), Body, Types), true) :-
    memberchk(handle(Tool, Handle), State),
    memberchk(hook(Tool, Hook), State),
    (   memberchk(in_tube(Cube, Tube), State)
    ->  true
    ;   memberchk(cube(Cube), State), memberchk(tube(Tube), State)
    ),
    !,
    include(about([Handle, Hook, Cube, Tube]), State, Body),
    Types0 = [Handle-handle, Hook-hook, Cube-cube, Tube-tube, Tool-tool],
    findall(V-value(Kind), (member(L, Body), arg(_, L, V), value_kind(V, Kind)), Values),
    sort(Values, Kinds),
    append(Types0, Kinds, Types).
example(_, _, _, none, false).

% about(Objects, Literal): Literal is not a type literal and is about Objects only.
about(Objects, Literal) :-
    \+ type_literal(Literal),
    compound(Literal),
    forall(arg(_, Literal, A), ( memberchk(A, Objects) ; value_kind(A, _) )).


%!  candidates(+State, -Candidates) is det.
%   One example per tool and hook of State, in the state's order: the tools the robot could try.
candidates(State, Candidates) :-
    findall(Tool-Hook, ( member(tool(Tool), State), member(hook(Tool, Hook), State) ), Pairs),
    findall(Tool-Hook-Example,
            ( member(Tool-Hook, Pairs), example(State, Tool, Hook, Example, true) ),
            Candidates).

%!  experiment_hypothesis(+VersionSpace, +How, -Hypothesis) is det.
%   The tool_pose clause an experiment runs with, as [Head|Body]: the conditions of h_g (what the
%   version space says must hold) and h_s's placement literals about the head's objects (where to put
%   the tool). An experiment beyond the version space (How, select_tool/4) tests a tool that h_g
%   rejects, so it runs with the placement alone.
experiment_hypothesis(version_space(clause(Head, HsBody, _), Hg, _, _), How, [Head|Body]) :-
    (   How == version_space
    ->  exclude(tool_placement_literal, Hg, Conditions)
    ;   Conditions = []
    ),
    include(placement_of(Head), HsBody, Placement),
    append(Conditions, Placement, Body).

% placement_of(Head, Literal): Literal places the tool pose's own objects (the head's), so the solver
% can make it a numeric goal.
placement_of(Head, Literal) :-
    tool_placement_literal(Literal),
    term_variables(Head, HeadVariables),
    term_variables(Literal, Variables),
    forall(member(V, Variables), ( member(H, HeadVariables), H == V )).

%!  select_tool(+VersionSpace, +Candidates, +Tried, -Choice) is semidet.
%   The paper's tool selection: of the Candidates (Tool-Hook-Example, candidates/2) not in Tried (the
%   Tool-Hook pairs that already failed in this configuration), the one that satisfies all of h_g's
%   conditions and most of h_s: Choice = choice(Tool, Hook, Example, Score, version_space). When none
%   satisfies h_g, the version space has no tool to offer, and the experiment tests the candidate
%   that covers most of h_s: How = beyond_version_space. Fails when no candidate is left.
select_tool(version_space(Hs, Hg, _, _), Candidates, Tried, choice(Tool, Hook, Example, Score, How)) :-
    exclude(tool_placement_literal, Hg, Conditions),
    exclude(tried(Tried), Candidates, Fresh),
    findall(E, member(_-_-E, Fresh), Examples),
    (   rank_tools(Hs, Conditions, Examples, [Score-Example|_])
    ->  How = version_space
    ;   rank_tools(Hs, [], Examples, [Score-Example|_]),
        How = beyond_version_space
    ),
    memberchk(Tool-Hook-Example, Fresh).

tried(Tried, Tool-Hook-_) :-
    memberchk(Tool-Hook, Tried).

%!  hypothesis_text(+Clause, -Text) is det.
%   Text is Clause written as readable Prolog.
hypothesis_text(Clause, Text) :-
    with_output_to(string(Text), portray_hypothesis(current_output, Clause)).

%!  write_hypothesis_file(+File, +VersionSpace, +Comment) is det.
%   Writes the learned hypothesis: h_s as the tool_pose clause, h_g as tool_pose_general, both readable,
%   and the version space's bounds with their typing as one learned/3 fact, which read_hypothesis_file/2
%   reads back (h_g sharing h_s's variables).
write_hypothesis_file(File, version_space(Hs, Hg, _, _), Comment) :-
    Hs = clause(Head, Body, Types),
    hg_clause(Hs, Hg, clause(_, HgBody, _)),
    Head =.. [_|Args],
    General =.. [tool_pose_general|Args],
    hypothesis_variable_names(Hs, Bindings),
    setup_call_cleanup(
        open(File, write, Out),
        ( format(Out, "% ~w~n~n", [Comment]),
          format(Out, "% h_s, the most specific hypothesis: the tool_pose clause.~n", []),
          portray_hypothesis(Out, Hs),
          format(Out, "~n% h_g, the most general hypothesis: what every tool that works must satisfy.~n", []),
          portray_hypothesis(Out, clause(General, HgBody, Types)),
          format(Out, "~n% Both bounds with their typing, as tooluse evaluate reads them.~n", []),
          portray_clause(Out, learned(clause(Head, Body, Types), HgBody), [variable_names(Bindings)])
        ),
        close(Out)).

%!  read_hypothesis_file(+File, -VersionSpace) is det.
%   The version space of a file write_hypothesis_file/3 wrote (no examples), or an error naming the file.
read_hypothesis_file(File, version_space(Hs, Hg, [], [])) :-
    setup_call_cleanup(open(File, read, In), read_learned(In, File, Hs, Hg), close(In)).

read_learned(In, File, Hs, Hg) :-
    read_term(In, Term, []),
    (   Term == end_of_file
    ->  existence_error(learned_hypothesis, File)
    ;   Term = learned(Hs, Hg)
    ->  true
    ;   read_learned(In, File, Hs, Hg)
    ).
