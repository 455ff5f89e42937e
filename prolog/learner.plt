/*  Tests of learner.pl: segmenting a demonstration, examples, candidates, experiments, tool choice,
    and the hypothesis file. Run alone with: swipl -q -g run_tests -t halt prolog/learner.plt
*/
:- use_module(learner).
:- use_module(ilp).
:- use_module(library(plunit)).
:- use_module(library(lists)).

% A scene: the cube against the tube's left wall, tool_1 with a hook on the left at the back,
% tool_2 with a hook on the right at the back.
structure([ attached_end(tool_1_handle, tool_1_hook_1, back), attached_end(tool_2_handle, tool_2_hook_1, back),
            attached_side(tool_1_handle, tool_1_hook_1, left), attached_side(tool_2_handle, tool_2_hook_1, right),
            cube(cube), gripper_empty, handle(tool_1, tool_1_handle), handle(tool_2, tool_2_handle),
            hook(tool_1, tool_1_hook_1), hook(tool_2, tool_2_hook_1), in_tube(cube, tube),
            in_tube_side(cube, tube, left), narrower(tool_1_hook_1, tool_1_handle),
            part_of(tool_1_handle, tool_1), part_of(tool_1_hook_1, tool_1),
            part_of(tool_2_handle, tool_2), part_of(tool_2_hook_1, tool_2),
            tool(tool_1), tool(tool_2), tube(tube) ]).

state(Added, Deleted, State) :-
    structure(S0),
    subtract(S0, Deleted, S1),
    append(S1, Added, S2),
    sort(S2, State).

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
    nth1(3, Trace, Before).

test(the_new_action_model_holds_the_change_no_known_action_explains) :-
    demonstration(Trace),
    tool_action_model(Trace, out_of_tube(cube, tube), action(tool_action, _, Add, Delete)),
    memberchk(out_of_tube(cube, tube), Add),
    memberchk(in_tube(cube, tube), Delete),
    memberchk(touching(tool_1_hook_1, cube, back), Delete).

test(segment_fails_when_the_goal_is_never_seen, [fail]) :-
    demonstration([S0, S1, S2|_]),
    tool_action_preconditions([S0, S1, S2], out_of_tube(cube, tube), _).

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
    experiment_hypothesis(VS, version_space, [Head|Body]),
    Head = tool_pose(_, _, _, _),
    Body = [First|Placement],
    First == Side,
    forall(member(L, Placement), memberchk(L, HsBody)),
    memberchk(touching(_, _, back), Placement),
    \+ ( member(L, Placement), L = attached_end(_, _, _) ),
    experiment_hypothesis(VS, beyond_version_space, [_|Beyond]),
    \+ memberchk(Side, Beyond).

test(select_tool_prefers_the_tool_most_like_the_demonstration) :-
    demonstration([S0, _, Placed|_]),
    example(Placed, tool_1, tool_1_hook_1, Demo, true),
    init_version_space(Demo, VS),
    candidates(S0, Candidates),
    select_tool(VS, Candidates, [], choice(Tool, Hook, _, _, How)),
    Tool-Hook-How == tool_1-tool_1_hook_1-version_space.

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
