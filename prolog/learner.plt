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
:- use_module(library(pairs)).
:- use_module(library(yall)).

% A scene: the cube against the tube's left wall, tool_1 with a hook on the left at the back, tool_2 with
% a hook on the right at the back, each in grasp 1 (the hand at the end away from the hook); in grasp 2
% the hook is at the front, on the other side.
structure([ attached_end(tool_1_grasp_1, tool_1_hook_1, back), attached_end(tool_2_grasp_1, tool_2_hook_1, back),
            attached_end(tool_1_grasp_2, tool_1_hook_1, front), attached_end(tool_2_grasp_2, tool_2_hook_1, front),
            attached_side(tool_1_grasp_1, tool_1_hook_1, left), attached_side(tool_2_grasp_1, tool_2_hook_1, right),
            attached_side(tool_1_grasp_2, tool_1_hook_1, right), attached_side(tool_2_grasp_2, tool_2_hook_1, left),
            cube(cube), graspable(tool_1), graspable(tool_2), gripper_empty,
            handle(tool_1, tool_1_grasp_1), handle(tool_1, tool_1_grasp_2),
            handle(tool_2, tool_2_grasp_1), handle(tool_2, tool_2_grasp_2),
            hook(tool_1, tool_1_hook_1), hook(tool_2, tool_2_hook_1), in_tube(cube, tube),
            in_tube_side(cube, tube, left),
            narrower(tool_1_hook_1, tool_1_grasp_1), narrower(tool_1_hook_1, tool_1_grasp_2),
            part_of(tool_1_grasp_1, tool_1), part_of(tool_1_grasp_2, tool_1), part_of(tool_1_hook_1, tool_1),
            part_of(tool_2_grasp_1, tool_2), part_of(tool_2_grasp_2, tool_2), part_of(tool_2_hook_1, tool_2),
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
    state([gripping(tool_1, tool_1_grasp_1)], [gripper_empty], S1),
    state([gripping(tool_1, tool_1_grasp_1), touching(tool_1_hook_1, cube, back),
           in_free_space(tool_1_grasp_1, tube), in_free_space(tool_1_grasp_2, tube)],
          [gripper_empty], S2),
    state([gripping(tool_1, tool_1_grasp_1), out_of_tube(cube, tube)],
          [gripper_empty, in_tube(cube, tube), in_tube_side(cube, tube, left)], S3),
    state([out_of_tube(cube, tube)], [in_tube(cube, tube), in_tube_side(cube, tube, left)], S4).

:- begin_tests(learner).

test(segment_finds_the_state_before_the_unexplained_pull) :-
    demonstration(Trace),
    tool_action_preconditions(tube, Trace, Before),
    nth1(3, Trace, Placed),
    msort(Placed, Before).

test(the_fixture_is_not_in_standard_order) :-
    demonstration([S0|_]),
    msort(S0, Sorted),
    assertion(Sorted \== S0).

test(the_new_action_model_holds_the_change_no_known_action_explains) :-
    demonstration(Trace),
    tool_action_model(tube, Trace, action(tool_action, Pre, Add, Delete)),
    assertion(Add == [out_of_tube(cube, tube)]),
    assertion(Delete == [in_free_space(tool_1_grasp_1, tube), in_free_space(tool_1_grasp_2, tube),
                         in_tube(cube, tube), in_tube_side(cube, tube, left),
                         touching(tool_1_hook_1, cube, back)]),
    nth1(3, Trace, Placed),
    msort(Placed, Sorted),
    assertion(Pre == Sorted).

test(the_new_action_model_does_not_depend_on_the_order_of_states) :-
    demonstration(Trace),
    maplist(reverse, Trace, Reversed),
    tool_action_model(tube, Trace, Action1),
    tool_action_model(tube, Reversed, Action2),
    assertion(Action1 == Action2).

test(examples_do_not_depend_on_the_order_of_states) :-
    demonstration([_, _, Placed|_]),
    reverse(Placed, Reversed),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, E1, true),
    example(tube, Reversed, tool_1, tool_1_grasp_1, tool_1_hook_1, E2, true),
    assertion(E1 == E2),
    E1 = clause(_, Body, _),
    assertion(msort(Body, Body)).

test(segment_fails_when_the_goal_is_never_seen, [fail]) :-
    demonstration([S0, S1, S2|_]),
    tool_action_preconditions(tube, [S0, S1, S2], _).

test(a_pull_that_also_leaves_the_tool_apart_from_the_cube_is_a_new_action) :-
    % The change looks like move_tool_away's (away_from added, touching deleted), which does not take the
    % cube out of the tube.
    demonstration([S0, S1, S2|_]),
    state([gripping(tool_1, tool_1_grasp_1), away_from(tool_1, cube), out_of_tube(cube, tube)],
          [gripper_empty, in_tube(cube, tube), in_tube_side(cube, tube, left)], Pulled),
    tool_action_model(tube, [S0, S1, S2, Pulled], action(tool_action, Pre, Add, _)),
    assertion(Add == [away_from(tool_1, cube), out_of_tube(cube, tube)]),
    msort(S2, Placed),
    assertion(Pre == Placed).

test(the_known_actions_are_those_that_do_not_use_the_tool_pose,
     [true(Names == [find_tool, grip_tool, move_tool_away, ungrip_tool])]) :-
    findall(Name, known_action(tube, Name), Names).

test(example_holds_the_tool_pose_objects_and_their_typing) :-
    demonstration([_, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, clause(Head, Body, Types), true),
    Head == tool_pose(tool_1_grasp_1, tool_1_hook_1, cube, tube),
    memberchk(touching(tool_1_hook_1, cube, back), Body),
    memberchk(attached_side(tool_1_grasp_1, tool_1_hook_1, left), Body),
    \+ memberchk(gripping(tool_1, tool_1_grasp_1), Body),  % not about the tool pose's objects
    \+ memberchk(attached_side(tool_1_grasp_2, tool_1_hook_1, right), Body),  % the other grasp's
    \+ memberchk(attached_end(tool_2_grasp_1, tool_2_hook_1, back), Body),
    \+ memberchk(cube(cube), Body),                       % type literals are the typing
    memberchk(tool_1_hook_1-hook, Types),
    memberchk(left-value(side), Types),
    memberchk(back-value(end), Types).

test(example_of_a_non_hook_is_not_found) :-
    demonstration([S0|_]),
    example(tube, S0, tool_1, tool_1_grasp_1, tool_1_grasp_2, none, Found),
    Found == false.

test(candidates_one_per_tool_grasp_and_hook) :-
    demonstration([S0|_]),
    candidates(tube, S0, Candidates),
    pairs_keys(Candidates, Uses),
    Uses == [use(tool_1, tool_1_grasp_1, tool_1_hook_1), use(tool_1, tool_1_grasp_2, tool_1_hook_1),
             use(tool_2, tool_2_grasp_1, tool_2_hook_1), use(tool_2, tool_2_grasp_2, tool_2_hook_1)].

test(experiment_takes_the_conditions_of_g_the_candidate_meets_and_hs_placement) :-
    demonstration([S0, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS0),
    VS0 = version_space(clause(_, HsBody, _), _, _, _),
    member(Side, HsBody), Side = attached_side(_, _, left), !,
    VS = version_space(clause(H, HsBody, T), [[Side]], [], []),
    VS0 = version_space(clause(H, _, T), _, _, _),
    example(tube, S0, tool_1, tool_1_grasp_1, tool_1_hook_1, Left, true),
    experiment_hypothesis(VS, Left, [Head|Body]),
    Head = tool_pose(_, _, _, _),
    Body = [First|Placement],
    First == Side,
    forall(member(L, Placement), memberchk(L, HsBody)),
    memberchk(touching(_, _, back), Placement),
    \+ ( member(L, Placement), L = attached_end(_, _, _) ),
    % tool_2's hook is on the right: it meets no clause of G, and runs with the placement alone
    example(tube, S0, tool_2, tool_2_grasp_1, tool_2_hook_1, Right, true),
    experiment_hypothesis(VS, Right, [_|Beyond]),
    \+ memberchk(Side, Beyond).

test(a_tool_the_gripper_cannot_hold_is_no_candidate) :-
    demonstration([S0|_]),
    subtract(S0, [graspable(tool_2)], S),
    candidates(tube, S, Candidates),
    findall(T, member(use(T, _, _)-_, Candidates), Tools),
    Tools == [tool_1, tool_1].

test(select_tool_prefers_the_tool_most_like_the_demonstration) :-
    demonstration([S0, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(tube, S0, Candidates),
    select_tool(VS, Candidates, [], choice(Use, _, _, How)),
    Use-How == use(tool_1, tool_1_grasp_1, tool_1_hook_1)-exploit.

test(select_tool_skips_what_failed_here) :-
    demonstration([S0, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(tube, S0, Candidates),
    select_tool(VS, Candidates, [use(tool_1, tool_1_grasp_1, tool_1_hook_1)], choice(Use1, _, _, _)),
    assertion(Use1 == use(tool_1, tool_1_grasp_2, tool_1_hook_1)),
    select_tool(VS, Candidates, [use(tool_1, tool_1_grasp_1, tool_1_hook_1), use(tool_1, tool_1_grasp_2, tool_1_hook_1)],
                choice(Use2, _, _, _)),
    assertion(Use2 == use(tool_2, tool_2_grasp_1, tool_2_hook_1)).

test(select_tool_goes_beyond_the_version_space_when_hg_rejects_all) :-
    demonstration([S0, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, version_space(Hs, _, P, N)),
    Hs = clause(_, HsBody, _),
    member(Narrow, HsBody), Narrow = narrower(_, _), !,
    candidates(tube, S0, Candidates),
    select_tool(version_space(Hs, [[Narrow]], P, N), Candidates,
                [use(tool_1, tool_1_grasp_1, tool_1_hook_1), use(tool_1, tool_1_grasp_2, tool_1_hook_1)],
                choice(use(Tool, _, _), _, _, How)),
    Tool-How == tool_2-beyond_version_space.

test(select_tool_fails_when_every_candidate_was_tried, [fail]) :-
    demonstration([S0, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(tube, S0, Candidates),
    pairs_keys(Candidates, Uses),
    select_tool(VS, Candidates, Uses, _).

% Tools for the experiments, each with one hook: scene_tool(Tool, End, Side, Width), its hook's end and side
% in grasp 1 and its width against the handle's. In grasp 2 the hook's end and side are the other ones.
scene_tool(tool_1, back, left, narrower).       % the teacher's tool
scene_tool(tool_2, back, right, wider).
scene_tool(tool_3, front, left, narrower).
scene_tool(tool_4, back, left, wider).
scene_tool(tool_5, front, left, wider).

other(back, front).
other(front, back).
other(left, right).
other(right, left).

% tool_literals(+Tool, -Literals): the literals of Tool lying on the table, in both grasps.
tool_literals(Tool, [ tool(Tool), graspable(Tool), hook(Tool, Hook), part_of(Hook, Tool)|Grasps ]) :-
    scene_tool(Tool, End, Side, W),
    atom_concat(Tool, '_hook_1', Hook),
    other(End, End2),
    other(Side, Side2),
    grasp_literals(Tool, 1, Hook, End, Side, W, Grasp1),
    grasp_literals(Tool, 2, Hook, End2, Side2, W, Grasp2),
    append(Grasp1, Grasp2, Grasps).

grasp_literals(Tool, Grasp, Hook, End, Side, W,
               [ handle(Tool, Handle), part_of(Handle, Tool), attached_end(Handle, Hook, End),
                 attached_side(Handle, Hook, Side), Width ]) :-
    atomic_list_concat([Tool, '_grasp_', Grasp], Handle),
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
    candidates(tube, State, Candidates).

% scene_vs(-VS): the version space after the teacher's demonstration with tool_1 in grasp 1, the cube
% against the left wall at a shallow depth, the hook touching its back.
scene_vs(VS) :-
    config_state(config(left, shallow), [tool_1], S0),
    append(S0, [touching(tool_1_hook_1, cube, back), in_free_space(tool_1_grasp_1, tube)], Placed),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS).

% learned(+Trials, +VS0, -VS): VS0 updated by each Outcome-Config-Tool (the table's example, in grasp 1)
% or Outcome-Config-Tool-Grasp in turn.
learned([], VS, VS).
learned([Trial|Trials], VS0, VS) :-
    (   Trial = Outcome-Config-Tool-Grasp -> true ; Trial = Outcome-Config-Tool, Grasp = 1 ),
    config_state(Config, [Tool], State),
    atom_concat(Tool, '_hook_1', Hook),
    atomic_list_concat([Tool, '_grasp_', Grasp], Handle),
    example(tube, State, Tool, Handle, Hook, Example, true),
    update_version_space(VS0, Outcome, Example, VS1),
    learned(Trials, VS1, VS).

% chosen(+Experiment, -Summary): Config-Tool-How-Tested of an experiment whose tool is held in grasp 1, or
% Config-Tool-Grasp-How-Tested in grasp 2.
chosen(experiment(Config, use(Tool, Handle, _), _, _, How, Tested), Summary) :-
    (   atom_concat(Tool, '_grasp_1', Handle)
    ->  Summary = Config-Tool-How-Tested
    ;   Summary = Config-Tool-grasp(2)-How-Tested
    ).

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
    VS = version_space(_, G, _, _),
    assertion(G = [[in_tube_side(_, _, left)]]),
    all_tools(Tools),
    option(config(right, shallow), Tools, Here),
    option(config(left, shallow), Tools, There),
    Tried = [config(right, shallow)-use(tool_1, tool_1_grasp_1, tool_1_hook_1)],
    choose_experiment(VS, [Here, There], Tried, 0, 3, E1),
    E1 = experiment(config(right, shallow), use(Tool, _, _), _, _, beyond_version_space, Tested),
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
    Tried = [config(left, shallow)-use(tool_3, tool_3_grasp_1, tool_3_hook_1),
             config(left, shallow)-use(tool_3, tool_3_grasp_2, tool_3_hook_1)],
    choose_experiment(VS, [Here, There], Tried, 3, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, deep)-tool_1-test-["in_tube_depth(Cube, Tube, shallow)"]).

test(no_experiment_when_everything_was_tried, [fail]) :-
    scene_vs(VS),
    option(config(left, shallow), [tool_1], Here),
    Here = _-Candidates,
    findall(config(left, shallow)-Use, member(Use-_, Candidates), Tried),
    choose_experiment(VS, [Here], Tried, 3, 3, _).

test(when_the_configuration_is_exhausted_a_test_elsewhere_comes_first) :-
    % before any run of successes: nothing is left to try against the right wall, and the left wall holds
    % a test (tool_3, its hook at the front)
    scene_vs(VS),
    option(config(right, deep), [tool_1], Here),
    Here = _-Candidates,
    findall(config(right, deep)-Use, member(Use-_, Candidates), Tried),
    option(config(left, shallow), [tool_1, tool_3], There),
    choose_experiment(VS, [Here, There], Tried, 0, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, shallow)-tool_3-test-["attached_end(Handle, Hook, back)"]).

test(a_candidate_that_tells_the_clauses_of_g_apart_is_a_test) :-
    % one negative, the demonstration's tool against the right wall and deep, leaves two equally small
    % clauses: the cube on the left, or shallow. The cube on the left and deep tells them apart.
    scene_vs(VS0),
    learned([negative-config(right, deep)-tool_1], VS0, VS),
    VS = version_space(_, G, _, _),
    assertion(G = [[in_tube_depth(_, _, shallow)], [in_tube_side(_, _, left)]]),
    option(config(right, deep), [tool_1], Here),
    option(config(left, deep), [tool_1], There),
    Tried = [config(right, deep)-use(tool_1, tool_1_grasp_1, tool_1_hook_1)],
    assertion(\+ converged(VS, [Here, There])),
    choose_experiment(VS, [Here, There], Tried, 3, 3, E),
    chosen(E, Chosen),
    assertion(Chosen == config(left, deep)-tool_1-test-["in_tube_depth(Cube, Tube, shallow)"]),
    % a success there generalises the depth away, and G keeps the side
    learned([positive-config(left, deep)-tool_1], VS, VS2),
    VS2 = version_space(_, G2, _, _),
    assertion(G2 = [[in_tube_side(_, _, left)]]).

test(not_converged_while_a_candidate_tests_h_s, [fail]) :-
    scene_vs(VS),
    option(config(left, shallow), [tool_1, tool_4], Here),
    converged(VS, [Here]).

test(the_hook_end_is_tested_by_the_other_grasp) :-
    % every tool at hand has its hook at the back in grasp 1; held in grasp 2, the teacher's tool has it at
    % the front (and on the right)
    scene_vs(VS),
    option(config(left, shallow), [tool_1, tool_2], Here),
    choose_experiment(VS, [Here], [], 3, 3, E),
    E = experiment(_, use(_, Handle, _), _, _, test, Tested),
    assertion(sub_atom(Handle, _, _, 0, '_grasp_2')),
    assertion(memberchk("attached_end(Handle, Hook, back)", Tested)).

test(converged_with_the_reasons_why_the_rest_is_untested) :-
    % tool_3 failed: its hook's end is in h_g. tool_5 is wide, but at the front too: h_g rejects it,
    % and no tool at hand is wide at the back, so `narrower` cannot be tested.
    scene_vs(VS0),
    learned([negative-config(left, shallow)-tool_3], VS0, VS),
    option(config(left, shallow), [tool_1, tool_3, tool_5], Here),
    % held by the ends of their hooks, tool_3 and tool_5 have their hooks at the back, on the right: a test
    % of the side
    assertion(\+ converged(VS, [Here])),
    Here = _-Candidates,
    include([use(Tool, Handle, _)-_]>>atom_concat(Tool, '_grasp_1', Handle), Candidates, InGrasp1),
    converged(VS, [config(left, shallow)-InGrasp1]),
    untested(VS, [config(left, shallow)-InGrasp1], Untested),
    assertion(Untested == [ untested("in_tube(Cube, Tube)", no_candidate_violates),
                            untested("narrower(Hook, Handle)", violating_it_also_violates_hg),
                            untested("attached_side(Handle, Hook, left)", no_candidate_violates),
                            untested("in_tube_depth(Cube, Tube, shallow)", no_candidate_violates),
                            untested("in_tube_side(Cube, Tube, left)", no_candidate_violates) ]),
    % tool_4, at hand in another configuration, can test it
    option(config(left, deep), [tool_4], There),
    assertion(\+ converged(VS, [config(left, shallow)-InGrasp1, There])).

test(hypothesis_file_round_trip) :-
    demonstration([_, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, version_space(Hs, _, _, _)),
    Hs = clause(_, [First, Second|_], _),
    tmp_file_stream(text, File, Stream), close(Stream),
    write_hypothesis_file(File, version_space(Hs, [[First], [Second]], [], []), 'a test'),
    read_hypothesis_file(File, version_space(Hs2, G2, [], [])),
    delete_file(File),
    Hs2 = clause(_, [First2, Second2|_], _),
    G2 = [[A], [B]],
    assertion(A-B == First2-Second2),                     % G shares h_s's variables again
    Hs2 =@= Hs.

test(a_file_of_one_h_g_is_read_as_g_of_one_clause) :-
    demonstration([_, _, Placed|_]),
    example(tube, Placed, tool_1, tool_1_grasp_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, version_space(Hs, _, _, _)),
    Hs = clause(Head, [First|Body], Types),
    tmp_file_stream(text, File, Stream),
    portray_clause(Stream, learned(clause(Head, [First|Body], Types), [First])),
    close(Stream),
    read_hypothesis_file(File, version_space(clause(_, [First2|_], _), G, [], [])),
    delete_file(File),
    assertion(G == [[First2]]).

test(reading_a_file_without_a_hypothesis_names_it, [error(existence_error(learned_hypothesis, File))]) :-
    tmp_file_stream(text, File, Stream),
    format(Stream, "foo(bar).~n", []), close(Stream),
    read_hypothesis_file(File, _).

:- end_tests(learner).
