/*  Tests of learner.pl: segmenting a demonstration, examples, candidates, experiments, tool choice,
    experiments that test the version space, convergence, and the hypothesis file.
    Run alone with: swipl -q -g run_tests -t halt prolog/learner.plt

    States are given in the translator's order (systems/translator.py sorts literals by name, then
    arguments), which is not Prolog's standard order: learner.pl must not depend on it.
*/
:- use_module(learner).
:- use_module(version_space, [init_version_space/2, update_version_space/4]).
:- use_module(library(plunit)).
:- use_module(library(lists)).

% A scene: the cube against the tube's left wall, tool_1 with a hook on the left at the back,
% tool_2 with a hook on the right at the back.
structure([ attached_end(tool_1_handle, tool_1_hook_1, back), attached_end(tool_2_handle, tool_2_hook_1, back),
            attached_side(tool_1_handle, tool_1_hook_1, left), attached_side(tool_2_handle, tool_2_hook_1, right),
            cube(cube), graspable(tool_1), graspable(tool_2), gripper_empty,
            handle(tool_1, tool_1_handle), handle(tool_2, tool_2_handle),
            hook(tool_1, tool_1_hook_1), hook(tool_2, tool_2_hook_1), in_tube(cube, tube),
            in_tube_side(cube, tube, left), narrower(tool_1_hook_1, tool_1_handle),
            part_of(tool_1_handle, tool_1), part_of(tool_1_hook_1, tool_1),
            part_of(tool_2_handle, tool_2), part_of(tool_2_hook_1, tool_2),
            tool(tool_1), tool(tool_2), tube(tube) ]).

state(Added, Deleted, State) :-
    structure(S0),
    subtract(S0, Deleted, S1),
    append(S1, Added, S2),
    translator_order(S2, State).

% translator_order(+Literals, -State): the literals as the translator sends them, sorted by name and
% then by arguments (a literal with no arguments, gripper_empty, among the g's).
translator_order(Literals, State) :-
    findall(Name-Args-L, ( member(L, Literals), L =.. [Name|Args] ), Keyed),
    msort(Keyed, Sorted),
    pairs_values(Sorted, State0),
    list_to_set(State0, State).

% The demonstration as the robot saw it at rest: on the table, gripped, placed, pulled, let go.
demonstration([S0, S1, S2, S3, S4]) :-
    state([], [], S0),
    state([gripping(tool_1)], [gripper_empty], S1),
    state([gripping(tool_1), touching(tool_1_hook_1, cube, back), in_free_space(tool_1_handle, tube)],
          [gripper_empty], S2),
    state([gripping(tool_1), out_of_tube(cube, tube)], [gripper_empty, in_tube(cube, tube), in_tube_side(cube, tube, left)], S3),
    state([out_of_tube(cube, tube)], [in_tube(cube, tube), in_tube_side(cube, tube, left)], S4).

:- begin_tests(learner).

test(segment_finds_the_state_before_the_unexplained_pull) :-
    demonstration(Trace),
    tool_action_preconditions(Trace, out_of_tube(cube, tube), Before),
    nth1(3, Trace, Placed),
    msort(Placed, Before).

test(the_fixture_is_not_in_standard_order) :-
    demonstration([S0|_]),
    msort(S0, Sorted),
    assertion(Sorted \== S0).

test(the_new_action_model_holds_the_change_no_known_action_explains) :-
    demonstration(Trace),
    tool_action_model(Trace, out_of_tube(cube, tube), action(tool_action, Pre, Add, Delete)),
    assertion(Add == [out_of_tube(cube, tube)]),
    assertion(Delete == [in_free_space(tool_1_handle, tube), in_tube(cube, tube),
                         in_tube_side(cube, tube, left), touching(tool_1_hook_1, cube, back)]),
    nth1(3, Trace, Placed),
    msort(Placed, Sorted),
    assertion(Pre == Sorted).

test(the_new_action_model_does_not_depend_on_the_order_of_states) :-
    demonstration(Trace),
    maplist(reverse, Trace, Reversed),
    tool_action_model(Trace, out_of_tube(cube, tube), Action1),
    tool_action_model(Reversed, out_of_tube(cube, tube), Action2),
    assertion(Action1 == Action2).

test(examples_do_not_depend_on_the_order_of_states) :-
    demonstration([_, _, Placed|_]),
    reverse(Placed, Reversed),
    example(Placed, tool_1, tool_1_hook_1, E1, true),
    example(Reversed, tool_1, tool_1_hook_1, E2, true),
    assertion(E1 == E2),
    E1 = clause(_, Body, _),
    assertion(msort(Body, Body)).

test(segment_fails_when_the_goal_is_never_seen, [fail]) :-
    demonstration([S0, S1, S2|_]),
    tool_action_preconditions([S0, S1, S2], out_of_tube(cube, tube), _).

test(a_pull_that_also_leaves_the_tool_apart_from_the_cube_is_a_new_action) :-
    % The change looks like move_tool_away's (away_from added, touching deleted), which does not take the
    % cube out of the tube.
    demonstration([S0, S1, S2|_]),
    state([gripping(tool_1), away_from(tool_1, cube), out_of_tube(cube, tube)],
          [gripper_empty, in_tube(cube, tube), in_tube_side(cube, tube, left)], Pulled),
    tool_action_model([S0, S1, S2, Pulled], out_of_tube(cube, tube), action(tool_action, Pre, Add, _)),
    assertion(Add == [away_from(tool_1, cube), out_of_tube(cube, tube)]),
    msort(S2, Placed),
    assertion(Pre == Placed).

test(the_known_actions_are_those_that_do_not_use_the_tool_pose,
     [true(Names == [find_tool, grip_tool, move_tool_away, ungrip_tool])]) :-
    findall(Name, known_action(Name), Names).

test(grip_is_explained_by_a_known_action) :-
    demonstration([S0, S1|_]),
    % gripping is an effect of grip_tool, so a goal made true by the same change would not be "new".
    \+ tool_action_preconditions([S0, S1], gripping(tool_1), _).

test(example_holds_the_tool_pose_objects_and_their_typing) :-
    demonstration([_, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, clause(Head, Body, Types), true),
    Head == tool_pose(tool_1_handle, tool_1_hook_1, cube, tube),
    memberchk(touching(tool_1_hook_1, cube, back), Body),
    memberchk(attached_side(tool_1_handle, tool_1_hook_1, left), Body),
    \+ memberchk(gripping(tool_1), Body),                 % not about the tool pose's objects
    \+ memberchk(attached_end(tool_2_handle, tool_2_hook_1, back), Body),
    \+ memberchk(cube(cube), Body),                       % type literals are the typing
    memberchk(tool_1_hook_1-hook, Types),
    memberchk(left-value(side), Types),
    memberchk(back-value(end), Types).

test(example_of_a_non_hook_is_not_found) :-
    demonstration([S0|_]),
    example(S0, tool_1, tool_1_handle, none, Found),
    Found == false.

test(candidates_one_per_tool_and_hook) :-
    demonstration([S0|_]),
    candidates(S0, Candidates),
    findall(T-K, member(T-K-_, Candidates), Pairs),
    Pairs == [tool_1-tool_1_hook_1, tool_2-tool_2_hook_1].

test(experiment_takes_hg_conditions_and_hs_placement) :-
    demonstration([_, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS0),
    VS0 = version_space(clause(_, HsBody, _), _, _, _),
    member(Side, HsBody), Side = attached_side(_, _, left), !,
    VS = version_space(clause(H, HsBody, T), [Side], [], []),
    VS0 = version_space(clause(H, _, T), _, _, _),
    experiment_hypothesis(VS, exploit, [Head|Body]),
    Head = tool_pose(_, _, _, _),
    Body = [First|Placement],
    First == Side,
    forall(member(L, Placement), memberchk(L, HsBody)),
    memberchk(touching(_, _, back), Placement),
    \+ ( member(L, Placement), L = attached_end(_, _, _) ),
    experiment_hypothesis(VS, beyond_version_space, [_|Beyond]),
    \+ memberchk(Side, Beyond).

test(a_tool_the_gripper_cannot_hold_is_no_candidate) :-
    demonstration([S0|_]),
    subtract(S0, [graspable(tool_2)], S),
    candidates(S, Candidates),
    findall(T, member(T-_-_, Candidates), Tools),
    Tools == [tool_1].

test(select_tool_prefers_the_tool_most_like_the_demonstration) :-
    demonstration([S0, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(S0, Candidates),
    select_tool(VS, Candidates, [], choice(Tool, Hook, _, _, How)),
    Tool-Hook-How == tool_1-tool_1_hook_1-exploit.

test(select_tool_skips_what_failed_here) :-
    demonstration([S0, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(S0, Candidates),
    select_tool(VS, Candidates, [tool_1-tool_1_hook_1], choice(Tool, _, _, _, _)),
    Tool == tool_2.

test(select_tool_goes_beyond_the_version_space_when_hg_rejects_all) :-
    demonstration([S0, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, version_space(Hs, _, P, N)),
    Hs = clause(_, HsBody, _),
    member(Narrow, HsBody), Narrow = narrower(_, _), !,
    candidates(S0, Candidates),
    select_tool(version_space(Hs, [Narrow], P, N), Candidates, [tool_1-tool_1_hook_1],
                choice(Tool, _, _, _, How)),
    Tool-How == tool_2-beyond_version_space.

test(select_tool_fails_when_every_candidate_was_tried, [fail]) :-
    demonstration([S0, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(S0, Candidates),
    select_tool(VS, Candidates, [tool_1-tool_1_hook_1, tool_2-tool_2_hook_1], _).

% Tools for the experiments, each with one hook: tool_N(End, Side, Width), Width the hook's width
% against the handle's.
scene_tool(tool_1, back, left, narrower).       % the teacher's tool
scene_tool(tool_2, back, right, wider).
scene_tool(tool_3, front, left, narrower).
scene_tool(tool_4, back, left, wider).
scene_tool(tool_5, front, left, wider).

% tool_literals(+Tool, -Literals): the literals of Tool lying on the table.
tool_literals(Tool, [ tool(Tool), graspable(Tool), handle(Tool, Handle), hook(Tool, Hook), part_of(Handle, Tool),
                      part_of(Hook, Tool), attached_end(Handle, Hook, End),
                      attached_side(Handle, Hook, Side), Width ]) :-
    scene_tool(Tool, End, Side, W),
    atom_concat(Tool, '_handle', Handle),
    atom_concat(Tool, '_hook_1', Hook),
    Width =.. [W, Hook, Handle].

% config_state(+Config, +Tools, -State): the state of config(Side, Depth) with Tools on the table, in
% the translator's order.
config_state(config(Side, Depth), Tools, State) :-
    maplist(tool_literals, Tools, ToolLiterals),
    append([[cube(cube), tube(tube), gripper_empty, in_tube(cube, tube),
             in_tube_side(cube, tube, Side), in_tube_depth(cube, tube, Depth)]|ToolLiterals], Literals),
    translator_order(Literals, State).

% option(+Config, +Tools, -Option): Config-Candidates for the Tools.
option(Config, Tools, Config-Candidates) :-
    config_state(Config, Tools, State),
    candidates(State, Candidates).

% scene_vs(-VS): the version space after the teacher's demonstration with tool_1, the cube against
% the left wall at a shallow depth, the hook touching its back.
scene_vs(VS) :-
    config_state(config(left, shallow), [tool_1], S0),
    append(S0, [touching(tool_1_hook_1, cube, back), in_free_space(tool_1_handle, tube)], Placed),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS).

% learned(+Trials, +VS0, -VS): VS0 updated by each Outcome-Config-Tool (the table's example) in turn.
learned([], VS, VS).
learned([Outcome-Config-Tool|Trials], VS0, VS) :-
    config_state(Config, [Tool], State),
    atom_concat(Tool, '_hook_1', Hook),
    example(State, Tool, Hook, Example, true),
    update_version_space(VS0, Outcome, Example, VS1),
    learned(Trials, VS1, VS).

% chosen(+Experiment, -Summary): Config-Tool-How-Tested of an experiment.
chosen(experiment(Config, Tool, _, _, _, How, Tested), Config-Tool-How-Tested).

all_tools([tool_1, tool_2, tool_3, tool_4, tool_5]).

test(exploit_the_demonstration_while_successes_are_few) :-
    scene_vs(VS),
    all_tools(Tools),
    option(config(left, shallow), Tools, Here),
    choose_experiment(VS, [Here], [], 0, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, shallow)-tool_1-exploit-[]).

test(after_k_successes_test_one_literal) :-
    % tool_3 (hook at the front) and tool_4 (a wide hook) each violate one condition of h_s; tool_5
    % both, tool_2 the side too
    scene_vs(VS),
    all_tools(Tools),
    option(config(left, shallow), Tools, Here),
    choose_experiment(VS, [Here], [], 3, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, shallow)-tool_3-test-["attached_end(Handle, Hook, back)"]).

test(a_test_prefers_one_literal_to_the_current_configuration) :-
    % in the current configuration every test violates two conditions (the side and the depth)
    scene_vs(VS),
    option(config(right, deep), [tool_1, tool_3], Here),
    option(config(left, shallow), [tool_1, tool_3], There),
    choose_experiment(VS, [Here, There], [], 3, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, shallow)-tool_3-test-["attached_end(Handle, Hook, back)"]).

test(a_test_prefers_the_current_configuration) :-
    scene_vs(VS),
    option(config(left, deep), [tool_1, tool_3], Here),
    option(config(left, shallow), [tool_1, tool_3], There),
    choose_experiment(VS, [Here, There], [], 3, 3, E1),
    chosen(E1, Chosen1),
    assertion(Chosen1 == config(left, deep)-tool_1-test-["in_tube_depth(Cube, Tube, shallow)"]),
    choose_experiment(VS, [There, Here], [], 3, 3, E2),
    chosen(E2, Chosen2),
    assertion(Chosen2 == config(left, shallow)-tool_3-test-["attached_end(Handle, Hook, back)"]).

test(a_test_at_no_loss_comes_early) :-
    % the cube moved to the right: the paper's choice, tool_1, violates the cube's side, and so
    % tests it, before any run of successes
    scene_vs(VS),
    all_tools(Tools),
    option(config(right, shallow), Tools, Here),
    choose_experiment(VS, [Here], [], 0, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(right, shallow)-tool_1-test-["in_tube_side(Cube, Tube, left)"]).

test(beyond_the_version_space_when_the_current_configuration_has_nothing_in_it) :-
    scene_vs(VS0),
    learned([negative-config(right, shallow)-tool_1], VS0, VS),
    VS = version_space(_, Hg, _, _),
    assertion(Hg = [in_tube_side(_, _, left)]),
    all_tools(Tools),
    option(config(right, shallow), Tools, Here),
    option(config(left, shallow), Tools, There),
    Tried = [config(right, shallow)-tool_1-tool_1_hook_1],
    choose_experiment(VS, [Here, There], Tried, 0, 3, E1),
    E1 = experiment(config(right, shallow), Tool, _, _, _, beyond_version_space, Tested),
    assertion(Tool == tool_3),                  % tool_3 keeps the hook's side; tool_2, tool_4 not
    assertion(memberchk("in_tube_side(Cube, Tube, left)", Tested)),
    % after K successes, a test elsewhere comes first
    choose_experiment(VS, [Here, There], Tried, 3, 3, E2),
    chosen(E2, Chosen2),
    assertion(Chosen2 == config(left, shallow)-tool_3-test-["attached_end(Handle, Hook, back)"]).

test(what_failed_in_a_configuration_is_not_tried_there_again) :-
    scene_vs(VS),
    option(config(left, shallow), [tool_1, tool_3], Here),
    option(config(left, deep), [tool_1, tool_3], There),
    choose_experiment(VS, [Here, There], [config(left, shallow)-tool_3-tool_3_hook_1], 3, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, deep)-tool_1-test-["in_tube_depth(Cube, Tube, shallow)"]).

test(no_experiment_when_everything_here_was_tried, [fail]) :-
    scene_vs(VS),
    option(config(left, shallow), [tool_1], Here),
    choose_experiment(VS, [Here], [config(left, shallow)-tool_1-tool_1_hook_1], 3, 3, _).

test(not_converged_while_a_candidate_tests_h_s, [fail]) :-
    scene_vs(VS),
    option(config(left, shallow), [tool_1, tool_4], Here),
    converged(VS, [Here], _).

test(converged_with_the_reasons_why_the_rest_is_untested) :-
    % tool_3 failed: its hook's end is in h_g. tool_5 is wide, but at the front too: h_g rejects it,
    % and no tool at hand is wide at the back, so `narrower` cannot be tested.
    scene_vs(VS0),
    learned([negative-config(left, shallow)-tool_3], VS0, VS),
    option(config(left, shallow), [tool_1, tool_3, tool_5], Here),
    converged(VS, [Here], Untested),
    assertion(Untested == [ untested("in_tube(Cube, Tube)", no_candidate_violates),
                            untested("narrower(Hook, Handle)", violating_it_also_violates_hg),
                            untested("attached_side(Handle, Hook, left)", no_candidate_violates),
                            untested("in_tube_depth(Cube, Tube, shallow)", no_candidate_violates),
                            untested("in_tube_side(Cube, Tube, left)", no_candidate_violates) ]),
    % tool_4, at hand in another configuration, can test it
    option(config(left, deep), [tool_1, tool_4], There),
    assertion(\+ converged(VS, [Here, There], _)).

test(hypothesis_file_round_trip) :-
    demonstration([_, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, version_space(Hs, _, _, _)),
    Hs = clause(_, [First|_], _),
    tmp_file_stream(text, File, Stream), close(Stream),
    write_hypothesis_file(File, version_space(Hs, [First], [], []), 'a test'),
    read_hypothesis_file(File, version_space(Hs2, Hg2, [], [])),
    delete_file(File),
    Hs2 = clause(_, [First2|_], _),
    Hg2 = [G],
    G == First2,                                          % h_g shares h_s's variables again
    Hs2 =@= Hs.

test(reading_a_file_without_a_hypothesis_names_it, [error(existence_error(learned_hypothesis, File))]) :-
    tmp_file_stream(text, File, Stream),
    format(Stream, "foo(bar).~n", []), close(Stream),
    read_hypothesis_file(File, _).

:- end_tests(learner).
