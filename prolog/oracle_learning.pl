/*  oracle_learning.pl -- Algorithm 2 played offline: the experiment selection of learner.pl against
    an oracle for the physics, to estimate trials to convergence without a simulation.

    A layout is the default scene's tube and cube with tools of the default tool sets
    (models/tools/wide_hooks.yaml, narrow_hooks.yaml) lying on the table; its literals are those
    world.pl derives from the tools' boxes, built as diagrams/scenario.py tool_parts builds them. The oracle labels a trial by the
    concept the physics implements for this task: the hook at the handle's back end, on the side the
    cube lies on, and short enough to fit across the tube beside its handle:

        attached_end(Handle, Hook, back), attached_side(Handle, Hook, Side),
        in_tube_side(Cube, Tube, Side), fits_across(Hook, Tube)

    A trial's example is the state with its tool placed as the constraint solver would: the hook's
    front face on the cube's back face, the handle along the cube's open side (world.pl derives the
    placement literals that then hold). The teacher demonstrates with the scenario's teacher tool, the
    cube against the left wall. After a success the cube goes against the other wall at a new depth;
    the options offered are the current configuration, the other wall, and both walls at a depth of
    the other kind (shallow or deep). A run ends when converged/3 holds, or after max_trials/1.

    Run the estimate:  swipl -g main -t halt prolog/oracle_learning.pl
*/
:- module(oracle_learning, [
    learning_run/4,             % +Family, +Seed, +K, -Run
    main/0
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(random)).
:- use_module(library(yaml)).
:- use_module(world).
:- use_module(version_space).
:- use_module(learner).

max_trials(30).

% The default scene's tube and cube (models/scenarios/default.yaml; diagrams/scenario.py defaults).
tube(mouth_x, 0.60). tube(center_y, -0.12). tube(inner_length, 0.25). tube(inner_width, 0.12).
tube(wall_thickness, 0.012).
cube_size(0.05).
depth_range(0.0, 0.20).         % the cube's front face behind the mouth (diagrams/randomize.py)

%!  learning_run(+Family, +Seed, +K, -Run) is det.
%   Plays Algorithm 2 on the layout Seed draws from Family (default_scene: the default scenario's
%   tools in a random order; tool_sets: five shapes drawn from both tool sets, the teacher's among
%   them). Run = run(Trials, Converged, HgText, Untested, Log): Trials is the number of trials after
%   the demonstration, Converged true or false, Log one trial(Config, Tool, Hook, How, Outcome) each.
learning_run(Family, Seed, K, run(Trials, Converged, HgText, Untested, Log)) :-
    set_random(seed(Seed)),
    layout(Family, Shapes, Teacher),
    draw_depth(Depth0),
    Demo0 = config(left, Depth0),
    nth1(T, Shapes, Teacher), !,
    tool_id(T, TeacherTool),
    placed_example(Shapes, Demo0, TeacherTool, 1, Demo),
    init_version_space(Demo, VS0),
    next_configuration(Demo0, Current),
    max_trials(N),
    trials(0, N, Shapes, K, Current, 0-0, [], VS0, VS, Log, Converged, Untested),
    length(Log, Trials),
    VS = version_space(Hs, Hg, _, _),
    hg_clause(Hs, Hg, HgClause),
    hypothesis_text(HgClause, HgText).

% trials(+I, +N, +Shapes, +K, +Current, +Successes-Longest, +Tried, +VS0, -VS, -Log, -Converged,
%        -Untested): trials I+1, ... from the Current configuration, Successes the current run of
%        successes and Longest the longest so far.
trials(I, N, Shapes, K, Current, Successes-Longest, Tried, VS0, VS, Log, Converged, Untested) :-
    options(Shapes, Current, Options),
    (   converged(VS0, Options, Untested0)
    ->  VS = VS0, Log = [], Converged = true, Untested = Untested0
    ;   I >= N
    ->  VS = VS0, Log = [], Converged = false, Untested = []
    ;   choose_experiment(VS0, Options, Tried, Longest, K,
                          experiment(Config, Tool, Hook, _, _, How, _))
    ->  oracle(Shapes, Config, Tool, Hook, Outcome),
        tool_hook_number(Tool, Hook, HookNumber),
        placed_example(Shapes, Config, Tool, HookNumber, Example),
        update_version_space(VS0, Outcome, Example, VS1),
        Log = [trial(Config, Tool, Hook, How, Outcome)|Log1],
        I1 is I + 1,
        (   Outcome == positive
        ->  Successes1 is Successes + 1, next_configuration(Config, Next), Tried1 = Tried
        ;   Successes1 = 0, Next = Config, Tried1 = [Config-Tool-Hook|Tried]
        ),
        Longest1 is max(Longest, Successes1),
        trials(I1, N, Shapes, K, Next, Successes1-Longest1, Tried1, VS1, VS, Log1, Converged, Untested)
    ;   VS = VS0, Log = [], Converged = false, Untested = []
    ).

% options(+Shapes, +Current, -Options): Config-Candidates for the current configuration, the other
% wall at the same depth, and both walls at a depth of the other kind.
options(Shapes, config(Side, Depth), Options) :-
    other_side(Side, Other),
    other_kind_depth(Depth, Depth2),
    maplist(option(Shapes), [config(Side, Depth), config(Other, Depth),
                             config(Side, Depth2), config(Other, Depth2)], Options).

option(Shapes, Config, Config-Candidates) :-
    table_state(Shapes, Config, State),
    candidates(State, Candidates).

other_side(left, right).
other_side(right, left).

next_configuration(config(Side, _), config(Other, Depth)) :-
    other_side(Side, Other),
    draw_depth(Depth).

% draw_depth(-Depth): a depth in depth_range/2, to the millimetre.
draw_depth(Depth) :-
    depth_range(Low, High),
    L is round(Low * 1000), H is round(High * 1000),
    random_between(L, H, Mm),
    Depth is Mm / 1000.

% other_kind_depth(+Depth, -Depth2): a depth of the other kind (shallow or deep) than Depth.
other_kind_depth(Depth, Depth2) :-
    depth_kind(Depth, Kind),
    repeat,
    draw_depth(Depth2),
    depth_kind(Depth2, Kind2),
    Kind2 \== Kind,
    !.

depth_kind(Depth, Kind) :-
    scene_objects([], config(left, Depth), Objects),
    box_world(Objects, [], World),
    holds(World, in_tube_depth(cube, tube, Kind)),
    !.

% oracle(+Shapes, +Config, +Tool, +Hook, -Outcome): what the physics does (see the module comment).
oracle(Shapes, Config, Tool, Hook, Outcome) :-
    table_state(Shapes, Config, State),
    example(State, Tool, Hook, clause(tool_pose(Handle, Hook, Cube, Tube), Body, _), true),
    (   memberchk(attached_end(Handle, Hook, back), Body),
        memberchk(attached_side(Handle, Hook, Side), Body),
        memberchk(in_tube_side(Cube, Tube, Side), Body),
        memberchk(fits_across(Hook, Tube), Body)
    ->  Outcome = positive
    ;   Outcome = negative
    ).

                 /*******************************
                 *    LAYOUTS FROM THE YAML     *
                 *******************************/

% layout(+Family, -Shapes, -Teacher): the tools' shapes in the order of their ids, and the teacher's.
layout(default_scene, Shapes, Teacher) :-
    scenario(Names, Teacher),
    random_permutation(Names, Shapes).
layout(tool_sets, Shapes, Teacher) :-
    scenario(_, Teacher),
    findall(Name, shape(Name, _), All),
    exclude(==(Teacher), All, Others),
    random_permutation(Others, Drawn),
    length(Four, 4),
    append(Four, _, Drawn),
    random_permutation([Teacher|Four], Shapes).

% scenario(-Shapes, -Teacher): the default scenario's tool shapes and its teacher's shape.
scenario(Shapes, Teacher) :-
    project_file('models/scenarios/default.yaml', File),
    yaml_read(File, Scenario),
    findall(Shape, ( member(Tool, Scenario.tools), atom_string(Shape, Tool.shape) ), Shapes),
    member(Tool, Scenario.tools),
    atom_string(Scenario.teacher_tool, Tool.name), !,
    atom_string(Teacher, Tool.shape).

% shape(?Name, -Shape): a shape of the default tool sets, shape(HandleLength, HandleWidth, Hooks),
% each hook hook(Length, Width, End, Side).
shape(Name, shape(L, W, Hooks)) :-
    member(Set, ['models/tools/wide_hooks.yaml', 'models/tools/narrow_hooks.yaml']),
    project_file(Set, File),
    yaml_read(File, Doc),
    dict_pairs(Doc.tools, _, Pairs),
    member(Name-Dict, Pairs),
    number_of(Dict.handle_length, L),
    number_of(Dict.handle_width, W),
    maplist(hook_of, Dict.hooks, Hooks).

hook_of(Dict, hook(L, W, End, Side)) :-
    number_of(Dict.length, L),
    number_of(Dict.width, W),
    atom_string(End, Dict.end),
    atom_string(Side, Dict.side).

number_of(Value, Number) :-
    (   number(Value) -> Number = Value ; number_string(Number, Value) ).

project_file(Relative, File) :-
    module_property(oracle_learning, file(Here)),
    file_directory_name(Here, Prolog),
    file_directory_name(Prolog, Root),
    directory_file_path(Root, Relative, File).

tool_id(I, Tool) :-
    format(atom(Tool), 'tool_~d', [I]).

tool_hook_number(Tool, Hook, N) :-
    atom_concat(Tool, '_hook_', Prefix),
    atom_concat(Prefix, NAtom, Hook),
    atom_number(NAtom, N).

                 /*******************************
                 *      STATES FROM BOXES       *
                 *******************************/

% table_state(+Shapes, +Config, -State): the abstract state with every tool on the table.
table_state(Shapes, Config, State) :-
    scene_objects(Shapes, Config, Objects),
    box_world(Objects, [], World),
    abstract_state(World, State).

% placed_example(+Shapes, +Config, +Tool, +HookNumber, -Example): the example of Tool's hook placed
% against the cube's back face, the handle along the cube's open side, the tool held.
placed_example(Shapes, Config, Tool, HookNumber, Example) :-
    scene_objects(Shapes, Config, Objects0),
    selectchk(tool(Tool, Box, Handle, Hooks), Objects0, Objects1),
    memberchk(cube(cube, Cube), Objects1),
    nth1(HookNumber, Hooks, Hook),
    Config = config(Side, _),
    placement(Side, Cube, Handle, Hook, Dx, Dy),
    maplist(moved(Dx, Dy), [Box, Handle|Hooks], [Box1, Handle1|Hooks1]),
    box_world([tool(Tool, Box1, Handle1, Hooks1)|Objects1], [Tool], World),
    abstract_state(World, State),
    format(atom(HookId), '~w_hook_~d', [Tool, HookNumber]),
    example(State, Tool, HookId, Example, true).

% box_world(+Objects, +Held, -World): the world of objects given by their boxes in W (world.pl's
% aligned_object/2), with Baxter's gripper (systems/baxter_names.py: it opens 0.041666, the fingertips
% overlap by 0.003).
box_world(Objects, Held, world(Aligned, Held, gripper(0.041666, 0.003))) :-
    maplist(aligned_object, Objects, Aligned).

placement(Side, box(_, CY0, CX1, CY1), box(_, HY0, _, HY1), box(KX0, _, _, _), Dx, Dy) :-
    Dx is CX1 - KX0,
    (   Side == left
    ->  Dy is CY0 - HY1
    ;   Dy is CY1 - HY0
    ).

moved(Dx, Dy, box(X0, Y0, X1, Y1), box(MX0, MY0, MX1, MY1)) :-
    MX0 is X0 + Dx, MY0 is Y0 + Dy, MX1 is X1 + Dx, MY1 is Y1 + Dy.

% scene_objects(+Shapes, +Config, -Objects): the tube, the cube of Config and the tools of Shapes,
% tool_I on the table with its handle's centre at (0.60, -0.30 - 0.14 (I - 1)), as world.pl takes them.
scene_objects(Shapes, config(Side, Depth), [tube(tube, TubeBox, Free), cube(cube, CubeBox)|Tools]) :-
    tube(mouth_x, MX), tube(center_y, CY), tube(inner_length, IL), tube(inner_width, IW),
    tube(wall_thickness, WT),
    Half is IW / 2,
    Outer is Half + WT,
    TY0 is CY - Outer, TY1 is CY + Outer, TX1 is MX + IL + WT,
    TubeBox = box(MX, TY0, TX1, TY1),
    FY0 is CY - Half, FY1 is CY + Half, FX1 is MX + IL,
    Free = box(MX, FY0, FX1, FY1),
    cube_size(S),
    CX0 is MX + Depth, CX1 is CX0 + S,
    (   Side == left -> CBY1 is CY + Half, CBY0 is CBY1 - S
    ;   CBY0 is CY - Half, CBY1 is CBY0 + S
    ),
    CubeBox = box(CX0, CBY0, CX1, CBY1),
    foldl(table_tool, Shapes, Tools, 1, _).

table_tool(Name, tool(Tool, Box, Handle, Hooks), I, I1) :-
    tool_id(I, Tool),
    X is 0.60, Y is -0.30 - 0.14 * (I - 1),
    once(shape(Name, Shape)),
    tool_parts(Shape, Parts),
    maplist(moved(X, Y), Parts, [Handle|Hooks]),
    footprint([Handle|Hooks], Box),
    I1 is I + 1.

% tool_parts(+Shape, -Boxes): the handle's box, then one per hook and side, in the tool's frame
% (diagrams/scenario.py tool_parts).
tool_parts(shape(L, W, Hooks), [box(HX0, HY0, HX1, HY1)|HookBoxes]) :-
    HX1 is L / 2, HX0 is -HX1, HY1 is W / 2, HY0 is -HY1,
    foldl(hook_boxes(HX1, HY1), Hooks, HookBoxes, []).

hook_boxes(HalfL, HalfW, hook(Length, Width, End, Side), Boxes, Tail) :-
    (   End == back -> X0 is HalfL - Width
    ;   End == front -> X0 is -HalfL
    ;   X0 is -Width / 2
    ),
    X1 is X0 + Width,
    (   Side == both -> Sides = [left, right] ; Sides = [Side] ),
    foldl(hook_box(X0, X1, HalfW, Length), Sides, Boxes, Tail).

hook_box(X0, X1, HalfW, Length, Side, [box(X0, Y0, X1, Y1)|Tail], Tail) :-
    (   Side == left -> Y0 = HalfW, Y1 is HalfW + Length
    ;   Y0 is -HalfW - Length, Y1 is -HalfW
    ).

footprint(Boxes, box(X0, Y0, X1, Y1)) :-
    findall(X, member(box(X, _, _, _), Boxes), X0s), min_list(X0s, X0),
    findall(Y, member(box(_, Y, _, _), Boxes), Y0s), min_list(Y0s, Y0),
    findall(X, member(box(_, _, X, _), Boxes), X1s), max_list(X1s, X1),
    findall(Y, member(box(_, _, _, Y), Boxes), Y1s), max_list(Y1s, Y1).

                 /*******************************
                 *           REPORT             *
                 *******************************/

%!  main is det.
%   Prints, for each family, the trials to convergence of seeds 0-19 with K = 3, their median, and
%   the final h_g of each run.
main :-
    forall(member(Family, [default_scene, tool_sets]), report(Family)).

report(Family) :-
    numlist(0, 19, Seeds),
    maplist([Seed, Seed-Run]>>learning_run(Family, Seed, 3, Run), Seeds, Runs),
    format("~w:~n", [Family]),
    forall(member(Seed-run(T, C, Hg, U, Log), Runs),
           ( format("  seed ~w: ~w trials, converged ~w~n", [Seed, T, C]),
             forall(member(Trial, Log), format("      ~w~n", [Trial])),
             format("    h_g: ~s", [Hg]),
             forall(member(untested(Text, Why), U), format("    untested ~s: ~w~n", [Text, Why])) )),
    findall(T, member(_-run(T, _, _, _, _), Runs), Ts),
    msort(Ts, Sorted),
    median(Sorted, Median),
    format("  trials to convergence ~w, median ~w~n~n", [Sorted, Median]).

median(Sorted, Median) :-
    length(Sorted, N),
    (   N mod 2 =:= 1
    ->  I is N // 2 + 1, nth1(I, Sorted, Median)
    ;   I is N // 2, J is I + 1, nth1(I, Sorted, A), nth1(J, Sorted, B), Median is (A + B) / 2
    ).
