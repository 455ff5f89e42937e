/*  oracle_learning.pl -- Algorithm 2 played offline: the experiment selection of learner.pl against
    an oracle for the physics, to estimate trials to convergence without a simulation
    (tests/prolog/test_oracle_learning.py runs it).

    A layout is a list of facts that Python writes from the scenario and its tool sets (the test's
    oracle_layout), so that the geometry is stated once, in systems/scene_geometry.py:

        tube(TubeBox, FreeBox)              the tube's outer and inner boxes in W
        cube(Side, Mm, CubeBox)             the cube's box in W against the Side wall, Mm millimetres
                                            behind the mouth, for every depth the cube can be at
        gripper(Opening, Overlap)           Baxter's gripper, as world.pl takes it
        shape(Name, [Handle|Hooks])         a shape of the tool sets: its boxes in the tool's frame
        place(I, X, Y)                      where tool_I lies: its handle's centre in W, square to W
        scenario(Shapes, Teacher)           the scenario's tools' shapes and the teacher's

    The oracle labels a trial by the concept the physics implements for this task: the hook at the
    handle's back end in the grasp the tool is held in (the end away from the hand), on the side the cube
    lies on, and short enough to fit across the tube beside its handle:

        attached_end(Handle, Hook, back), attached_side(Handle, Hook, Side),
        in_tube_side(Cube, Tube, Side), fits_across(Hook, Tube)

    A trial's example is the state with its tool placed as the constraint solver would: the hook's
    front face on the cube's back face, the handle along the cube's open side, the tool turned half a
    turn for grasp 2 (world.pl derives the placement literals that then hold). The teacher demonstrates with the scenario's teacher tool, the
    cube against the left wall. After a success the cube goes against the other wall at a new depth;
    the options offered are the current configuration, the other wall, and both walls at a depth of
    the other kind (shallow or deep). A run ends when converged/2 holds, or after max_trials/1.
*/
:- module(oracle_learning, [
    learning_run/5              % +Layout, +Family, +Seed, +K, -Run
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(random)).
:- use_module('../../prolog/world', [aligned_object/2, abstract_state/3, holds/3]).
:- use_module('../../prolog/version_space', [init_version_space/2, update_version_space/4,
                                              hg_clause/3]).
:- use_module('../../prolog/learner', [example/7, candidates/3, choose_experiment/6, converged/2,
                                        untested/3, hypothesis_text/2]).

max_trials(30).

%!  learning_run(+Layout, +Family, +Seed, +K, -Run) is det.
%   Plays Algorithm 2 on the layout Seed draws from Family (default_scene: the scenario's tools in a
%   random order; tool_sets: five shapes drawn from the tool sets, the teacher's among them). Run =
%   run(Trials, Converged, HgText, Untested, Log): Trials is the number of trials after the
%   demonstration, Converged true or false, HgText the clauses of G, Log one trial(Config, Use, How,
%   Outcome) each.
learning_run(Layout, Family, Seed, K, run(Trials, Converged, HgText, Untested, Log)) :-
    set_random(seed(Seed)),
    layout(Layout, Family, Shapes, Teacher),
    draw_depth(Layout, Depth0),
    Demo0 = config(left, Depth0),
    nth1(T, Shapes, Teacher), !,
    tool_id(T, TeacherTool),
    placed_example(Layout-Shapes, Demo0, use(TeacherTool, _, _), 1, 1, Demo),
    init_version_space(Demo, VS0),
    next_configuration(Layout, Demo0, Current),
    max_trials(N),
    trials(0, N, Layout-Shapes, K, Current, 0-0, [], VS0, VS, Log, Converged, Untested),
    length(Log, Trials),
    VS = version_space(Hs, G, _, _),
    maplist(hg_text(Hs), G, Texts),
    atomic_list_concat(Texts, HgText).

hg_text(Hs, Hg, Text) :-
    hg_clause(Hs, Hg, Clause),
    hypothesis_text(Clause, Text).

% trials(+I, +N, +Scene, +K, +Current, +Successes-Longest, +Tried, +VS0, -VS, -Log, -Converged,
%        -Untested): trials I+1, ... from the Current configuration, Successes the current run of
%        successes and Longest the longest so far; Scene is Layout-Shapes, the tools' shapes in the
%        order of their ids.
trials(I, N, Scene, K, Current, Successes-Longest, Tried, VS0, VS, Log, Converged, Untested) :-
    options(Scene, Current, Options),
    (   converged(VS0, Options)
    ->  VS = VS0, Log = [], Converged = true, untested(VS0, Options, Untested)
    ;   I >= N
    ->  VS = VS0, Log = [], Converged = false, Untested = []
    ;   choose_experiment(VS0, Options, Tried, Longest, K, experiment(Config, Use, _, _, How, _))
    ->  oracle(Scene, Config, Use, Outcome),
        Use = use(_, Handle, Hook),
        part_number(Handle, Grasp),
        part_number(Hook, HookNumber),
        placed_example(Scene, Config, Use, Grasp, HookNumber, Example),
        update_version_space(VS0, Outcome, Example, VS1),
        Log = [trial(Config, Use, How, Outcome)|Log1],
        I1 is I + 1,
        Scene = Layout-_,
        (   Outcome == positive
        ->  Successes1 is Successes + 1, next_configuration(Layout, Config, Next), Tried1 = Tried
        ;   Successes1 = 0, Next = Config, Tried1 = [Config-Use|Tried]
        ),
        Longest1 is max(Longest, Successes1),
        trials(I1, N, Scene, K, Next, Successes1-Longest1, Tried1, VS1, VS, Log1, Converged, Untested)
    ;   VS = VS0, Log = [], Converged = false, Untested = []
    ).

% options(+Scene, +Current, -Options): Config-Candidates for the current configuration, the other
% wall at the same depth, and both walls at a depth of the other kind.
options(Scene, config(Side, Depth), Options) :-
    Scene = Layout-_,
    other_side(Side, Other),
    other_kind_depth(Layout, Depth, Depth2),
    maplist(option(Scene), [config(Side, Depth), config(Other, Depth),
                            config(Side, Depth2), config(Other, Depth2)], Options).

option(Scene, Config, Config-Candidates) :-
    table_state(Scene, Config, State),
    candidates(tube, State, Candidates).

other_side(left, right).
other_side(right, left).

next_configuration(Layout, config(Side, _), config(Other, Depth)) :-
    other_side(Side, Other),
    draw_depth(Layout, Depth).

% draw_depth(+Layout, -Depth): a depth the cube can be at, to the millimetre.
draw_depth(Layout, Depth) :-
    depth_range(Layout, Low, High),
    random_between(Low, High, Mm),
    Depth is Mm / 1000.

% depth_range(+Layout, -Low, -High): the least and the greatest depth of the layout's cube, in mm.
depth_range(Layout, Low, High) :-
    findall(Mm, member(cube(_, Mm, _), Layout), Mms),
    min_list(Mms, Low),
    max_list(Mms, High).

% other_kind_depth(+Layout, +Depth, -Depth2): a depth of the other kind (shallow or deep) than Depth.
other_kind_depth(Layout, Depth, Depth2) :-
    depth_kind(Layout, Depth, Kind),
    repeat,
    draw_depth(Layout, Depth2),
    depth_kind(Layout, Depth2, Kind2),
    Kind2 \== Kind,
    !.

depth_kind(Layout, Depth, Kind) :-
    scene_objects(Layout-[], config(left, Depth), Objects),
    box_world(Layout, Objects, [], World),
    holds(tube, World, in_tube_depth(cube, tube, Kind)),
    !.

% oracle(+Scene, +Config, +Use, -Outcome): what the physics does (see the module comment).
oracle(Scene, Config, use(Tool, Handle, Hook), Outcome) :-
    table_state(Scene, Config, State),
    example(tube, State, Tool, Handle, Hook, clause(tool_pose(Handle, Hook, Cube, Tube), Body, _), true),
    (   memberchk(attached_end(Handle, Hook, back), Body),
        memberchk(attached_side(Handle, Hook, Side), Body),
        memberchk(in_tube_side(Cube, Tube, Side), Body),
        memberchk(fits_across(Hook, Tube), Body)
    ->  Outcome = positive
    ;   Outcome = negative
    ).

% layout(+Layout, +Family, -Shapes, -Teacher): the tools' shapes in the order of their ids, and the
% teacher's.
layout(Layout, default_scene, Shapes, Teacher) :-
    memberchk(scenario(Names, Teacher), Layout),
    random_permutation(Names, Shapes).
layout(Layout, tool_sets, Shapes, Teacher) :-
    memberchk(scenario(_, Teacher), Layout),
    findall(Name, member(shape(Name, _), Layout), All),
    exclude(==(Teacher), All, Others),
    random_permutation(Others, Drawn),
    length(Four, 4),
    append(Four, _, Drawn),
    random_permutation([Teacher|Four], Shapes).

tool_id(I, Tool) :-
    format(atom(Tool), 'tool_~d', [I]).

% part_number(+Part, -N): the number a part's name ends in (<tool>_grasp_N, <tool>_hook_N).
part_number(Part, N) :-
    atomic_list_concat(Pieces, '_', Part),
    last(Pieces, Last),
    atom_number(Last, N).

                 /*******************************
                 *      STATES FROM BOXES       *
                 *******************************/

% table_state(+Scene, +Config, -State): the abstract state with every tool on the table.
table_state(Scene, Config, State) :-
    Scene = Layout-_,
    scene_objects(Scene, Config, Objects),
    box_world(Layout, Objects, [], World),
    abstract_state(tube, World, State).

% placed_example(+Scene, +Config, +Use, +Grasp, +HookNumber, -Example): the example of the use's tool held in
% Grasp, its hook HookNumber placed against the cube's back face, the handle along the cube's open side. In
% grasp 2 the tool lies turned half a turn about its handle's centre: the frame that world.pl then gives
% it is the grasp's own, and its grasp 1 (whose handle object names the example) is the use's grasp.
placed_example(Scene, Config, use(Tool, _, _), Grasp, HookNumber, Example) :-
    Scene = Layout-_,
    scene_objects(Scene, Config, Objects0),
    selectchk(tool(Tool, Box0, Handle0, Hooks0), Objects0, Objects1),
    (   Grasp =:= 1
    ->  [Box, Handle|Hooks] = [Box0, Handle0|Hooks0]
    ;   maplist(turned_about(Handle0), [Box0, Handle0|Hooks0], [Box, Handle|Hooks])
    ),
    memberchk(cube(cube, Cube), Objects1),
    nth1(HookNumber, Hooks, Hook),
    Config = config(Side, _),
    placement(Side, Cube, Handle, Hook, Dx, Dy),
    maplist(moved(Dx, Dy), [Box, Handle|Hooks], [Box1, Handle1|Hooks1]),
    box_world(Layout, [tool(Tool, Box1, Handle1, Hooks1)|Objects1], [held(Tool, 1)], World),
    abstract_state(tube, World, State),
    format(atom(HookId), '~w_hook_~d', [Tool, HookNumber]),
    format(atom(HandleId), '~w_grasp_1', [Tool]),
    example(tube, State, Tool, HandleId, HookId, Example, true).

% turned_about(+Handle, +Box, -Turned): Box turned half a turn about the centre of the box Handle.
turned_about(box(HX0, HY0, HX1, HY1), box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :-
    A0 is HX0 + HX1 - X1, A1 is HX0 + HX1 - X0,
    B0 is HY0 + HY1 - Y1, B1 is HY0 + HY1 - Y0.

% box_world(+Layout, +Objects, +Held, -World): the world of objects given by their boxes in W
% (world.pl's aligned_object/2), with the layout's gripper.
box_world(Layout, Objects, Held, world(Aligned, Held, Gripper)) :-
    memberchk(gripper(Opening, Overlap), Layout),
    Gripper = gripper(Opening, Overlap),
    maplist(aligned_object, Objects, Aligned).

placement(Side, box(_, CY0, CX1, CY1), box(_, HY0, _, HY1), box(KX0, _, _, _), Dx, Dy) :-
    Dx is CX1 - KX0,
    (   Side == left
    ->  Dy is CY0 - HY1
    ;   Dy is CY1 - HY0
    ).

moved(Dx, Dy, box(X0, Y0, X1, Y1), box(MX0, MY0, MX1, MY1)) :-
    MX0 is X0 + Dx, MY0 is Y0 + Dy, MX1 is X1 + Dx, MY1 is Y1 + Dy.

% scene_objects(+Scene, +Config, -Objects): the tube, the cube of Config and the tools of Scene,
% tool_I at the layout's place I, as world.pl takes them.
scene_objects(Layout-Shapes, config(Side, Depth), [tube(tube, TubeBox, Free), cube(cube, CubeBox)|Tools]) :-
    memberchk(tube(TubeBox, Free), Layout),
    Mm is round(Depth * 1000),
    memberchk(cube(Side, Mm, CubeBox), Layout),
    foldl(table_tool(Layout), Shapes, Tools, 1, _).

table_tool(Layout, Name, tool(Tool, Box, Handle, Hooks), I, I1) :-
    tool_id(I, Tool),
    memberchk(place(I, X, Y), Layout),
    memberchk(shape(Name, Parts), Layout),
    maplist(moved(X, Y), Parts, [Handle|Hooks]),
    footprint([Handle|Hooks], Box),
    I1 is I + 1.

footprint(Boxes, box(X0, Y0, X1, Y1)) :-
    findall(X, member(box(X, _, _, _), Boxes), X0s), min_list(X0s, X0),
    findall(Y, member(box(_, Y, _, _), Boxes), Y0s), min_list(Y0s, Y0),
    findall(X, member(box(_, _, X, _), Boxes), X1s), max_list(X1s, X1),
    findall(Y, member(box(_, _, _, Y), Boxes), Y1s), max_list(Y1s, Y1).
