/*  Tests of geometry.pl: the three readings of each literal's meaning held against each other on random
    boxes. Run alone: swipl -q -g run_tests -t halt prolog/geometry.plt

    world.pl checks a literal on numbers with slack(T, T); solver.pl posts it with the held tool's place
    free and slack(T, 0); design.pl with the tool's sizes free and slack(T + M, T - M). They agree when:
      - on numbers, the check (satisfied/1, and numeric_goal/3's compiled goal) and clpr (post/1) accept the
        same boxes: they could part only where a strict comparison meets its bound exactly (clpr posts the
        closure), which random reals do not hit;
      - a slack that asks less keeps every literal that one asking more gives; with world's slack the cases
        of a literal exclude each other (and cover every box, for attached_end and in_tube_depth), as
        world.pl's if-then-else chains take them;
      - world.pl's abstract state holds a literal exactly when its meaning holds on the view's boxes;
      - the solver's pose, the tool put there, makes every literal it kept hold for world.pl (the solver
        asks for contact and containment exactly, so the tolerance is left for the robot), and the solver
        drops nothing from a set of literals that some pose meets with its slack;
      - a designed tool, built as boxes and perceived with errors well inside the design's margin, has
        every structural and placement literal of the clause it was designed for.
    Scenes are in the tube's frame U (the mouth at the origin, +x into the tube) put into W at a random
    pose. The random generator is seeded: every run tries the same cases.
*/
:- use_module(geometry).
:- use_module(world).
:- use_module(solver).
:- use_module(design).
:- use_module(library(plunit)).
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(yall)).

gripper(gripper(0.041666, 0.003)).

uniform(Low, High, X) :- random(U), X is Low + (High - Low) * U.

% interval(+Low, +High, -A0, -A1): a random interval in [Low, High], at least a millimetre long.
interval(Low, High, A0, A1) :-
    uniform(Low, High, A), uniform(Low, High, B),
    A0 is min(A, B), A1 is max(max(A, B), A0 + 0.001).

random_box(box(X0, Y0, X1, Y1)) :- interval(-0.06, 0.06, X0, X1), interval(-0.06, 0.06, Y0, Y1).

random_size(size(L, W)) :- uniform(0.001, 0.08, L), uniform(0.001, 0.08, W).

% A slack of the kind the readings use: Clearly from 0, Within either side of 0.
random_slack(slack(Clearly, Within)) :- uniform(0.0, 0.01, Clearly), uniform(-0.01, 0.01, Within).

% random_literal(-Literal): a literal of meaning/3 with random boxes and sizes, its value left unbound.
random_literal(Literal) :-
    random_member(Template, [in_tube(b, b), in_tube_side(b, b, _), in_tube_depth(b, b, _), out_of_tube(b, b),
                             attached_end(b, b, _), attached_side(b, b, _), narrower(s, s), wider(s, s),
                             longer(s, s), shorter(s, s), fits_across(s, s, s), graspable(s, n),
                             touching(b, b, _), in_free_space(b, b), apart(b, b), away_from([b, b], b),
                             between_walls(b, b), before_back_wall(b, b), beside(b, b, _)]),
    filled(Template, Literal).

% filled(Template, Term): b a random box, s a random size, n a number; unbound values stay so.
filled(Template, Template) :- var(Template), !.
filled(b, Box) :- !, random_box(Box).
filled(s, Size) :- !, random_size(Size).
filled(n, X) :- !, uniform(0.0, 0.08, X).
filled(Template, Term) :-
    compound(Template), !,
    Template =.. [Name|Args], maplist(filled, Args, Filled), Term =.. [Name|Filled].
filled(Atomic, Atomic).

% Against a cube's face often enough: the part's facing side within a centimetre of the face.
random_contact(touching(Part, Cube, Face)) :-
    random_member(Face, [back, front, left, right]),
    Cube = box(0.0, 0.0, 0.05, 0.05),
    interval(-0.05, 0.1, A0, A1), uniform(-0.01, 0.01, Offset), uniform(0.01, 0.08, Depth),
    contact_box(Face, A0, A1, Offset, Depth, Part).

contact_box(back, Y0, Y1, E, D, box(X0, Y0, X1, Y1)) :- X0 is 0.05 + E, X1 is X0 + D.
contact_box(front, Y0, Y1, E, D, box(X0, Y0, X1, Y1)) :- X1 is E, X0 is X1 - D.
contact_box(left, X0, X1, E, D, box(X0, Y0, X1, Y1)) :- Y0 is 0.05 + E, Y1 is Y0 + D.
contact_box(right, X0, X1, E, D, box(X0, Y0, X1, Y1)) :- Y1 is E, Y0 is Y1 - D.

holds_with(Literal, Slack) :- meaning(Literal, Slack, Constraints), satisfied(Constraints).

convex(Constraints) :- \+ memberchk(any(_), Constraints).

% The placement of U in W the scenes are put at, and a scene's objects there (boxes stay in their own
% frames).
random_tube_pose(pose(X, Y, Yaw)) :- uniform(0.3, 0.8, X), uniform(-0.3, 0.3, Y), uniform(-pi, pi, Yaw).

placed(pose(X, Y, Yaw), Object, Placed) :-
    Object =.. [Kind, Id, pose(OX, OY, OYaw)|Boxes],
    WX is X + cos(Yaw) * OX - sin(Yaw) * OY,
    WY is Y + sin(Yaw) * OX + cos(Yaw) * OY,
    WYaw is Yaw + OYaw,
    Placed =.. [Kind, Id, pose(WX, WY, WYaw)|Boxes].

% random_tube(-Tube): walls 0.012 thick around a free floor Length long, 2 HalfWidth wide.
random_tube(tube(tube, pose(0.0, 0.0, 0.0), box(0.0, NOuter, Back, Outer), box(0.0, NHalf, Length, Half))) :-
    uniform(0.18, 0.32, Length), uniform(0.05, 0.08, Half),
    Outer is Half + 0.012, Back is Length + 0.012, NOuter is -Outer, NHalf is -Half.

% random_cube(+Tube, -Cube): in the tube, against a wall or not, near the axis or the middle, or out.
random_cube(tube(_, _, _, box(_, _, Length, Half)), cube(cube, pose(X, Y, 0.0), box(N, N, H, H))) :-
    uniform(0.02, 0.05, Size), H is Size / 2, N is -H,
    uniform(-0.08, Length, X), Y0 is H - Half, Y1 is Half - H, uniform(Y0, Y1, Y).

% random_tool(+Id, -Tool): a handle and up to two hooks in T, each hook near an end or the middle and
% on a side, its back face a few millimetres either way of where that puts it.
random_tool(Id, tool(Id, pose(0.0, 0.0, 0.0), box(NHL, NHW, HL, HW), Hooks)) :-
    uniform(0.075, 0.175, HL), uniform(0.004, 0.0225, HW), NHL is -HL, NHW is -HW,
    random_between(0, 2, N),
    length(Hooks, N),
    maplist(random_hook(HL, HW), Hooks).

random_hook(HL, HW, box(X0, Y0, X1, Y1)) :-
    uniform(0.008, 0.04, Width), uniform(0.01, 0.09, Length), uniform(-0.008, 0.008, Shift),
    random_member(End, [back, front, middle]),
    (   End == back -> X1 is HL + Shift ; End == front -> X1 is -HL + Width + Shift ; X1 is Width / 2 + Shift ),
    X0 is X1 - Width,
    uniform(0.0, 0.01, Into),
    (   maybe -> Y0 is HW - Into, Y1 is Y0 + Length ; Y1 is Into - HW, Y0 is Y1 - Length ).

% posed(+Tool, +Cube, -Posed): the tool at a random pose in U: far off at any yaw; somewhere over the
% tube, square to it; or square to it with a part within a centimetre of a face of the cube.
posed(Tool, Cube, Posed) :-
    Tool = tool(Id, _, Handle, Hooks),
    random_between(1, 3, How),
    (   How == 1
    ->  uniform(-0.6, -0.25, X), uniform(-0.5, 0.5, Y), uniform(-pi, pi, Yaw)
    ;   How == 2
    ->  uniform(-0.1, 0.3, X), uniform(-0.08, 0.08, Y), Yaw = 0.0
    ;   random_member(box(A0, B0, A1, B1), [Handle|Hooks]),
        Cube = cube(_, pose(CX, CY, _), box(C0, D0, C1, D1)),
        CX0 is CX + C0, CX1 is CX + C1, CY0 is CY + D0, CY1 is CY + D1,
        uniform(-0.01, 0.01, E), Yaw = 0.0,
        random_member(Face, [back, front, left, right]),
        face_pose(Face, A0, B0, A1, B1, CX0, CY0, CX1, CY1, E, X, Y)
    ),
    Posed = tool(Id, pose(X, Y, Yaw), Handle, Hooks).

face_pose(back, A0, B0, _, B1, _, CY0, CX1, CY1, E, X, Y) :-
    X is CX1 + E - A0, Y0 is CY0 - B1, Y1 is CY1 - B0, uniform(Y0, Y1, Y).
face_pose(front, _, B0, A1, B1, CX0, CY0, _, CY1, E, X, Y) :-
    X is CX0 + E - A1, Y0 is CY0 - B1, Y1 is CY1 - B0, uniform(Y0, Y1, Y).
face_pose(left, A0, B0, A1, _, CX0, _, CX1, CY1, E, X, Y) :-
    Y is CY1 + E - B0, X0 is CX0 - A1, X1 is CX1 - A0, uniform(X0, X1, X).
face_pose(right, A0, _, A1, B1, CX0, CY0, CX1, _, E, X, Y) :-
    Y is CY0 + E - B1, X0 is CX0 - A1, X1 is CX1 - A0, uniform(X0, X1, X).

random_posed_tool(Cube, I, Tool) :-
    atom_concat(tool_, I, Id),
    random_tool(Id, Tool0),
    posed(Tool0, Cube, Tool).

% random_world(-World): the tube, the cube and one to three tools, put into W.
random_world(World) :-
    random_tube(Tube), random_cube(Tube, Cube),
    random_between(1, 3, N), numlist(1, N, Ns),
    maplist(random_posed_tool(Cube), Ns, Tools),
    random_tube_pose(X_WU),
    maplist(placed(X_WU), [Tube, Cube|Tools], Objects),
    ( maybe -> random_member(Grasp, [1, 2]), Held = [held(tool_1, Grasp)] ; Held = [] ),
    gripper(Gripper),
    World = world(Objects, Held, Gripper).

% candidate(+World, +View, +State, -Literal, -Meaning): a literal world.pl may state of the view's objects,
% and its meaning on their boxes, sharing the value left unbound.
candidate(world(Objects, _, gripper(Opening, Margin)), View, State, Literal, Meaning) :-
    memberchk(tube(U, _, Outer, _), Objects),
    free_space_box(View, U, Free),
    part_of_size(tube, Free, FreeSize),
    frame_box(View, cube, Cube),
    (   member(Literal-Meaning, [in_tube(cube, U)-in_tube(Cube, Outer),
                                 in_tube_side(cube, U, V)-in_tube_side(Cube, Outer, V),
                                 in_tube_depth(cube, U, D)-in_tube_depth(Cube, Outer, D),
                                 out_of_tube(cube, U)-out_of_tube(Cube, Outer)])
    ;   member(handle(T, H), State),
        grasp_name(T, Grasp, H),
        sizes(View, State, Grasp, H, HandleBox, HandleSize),
        (   Grip is Opening - Margin,
            Literal-Meaning = graspable(T)-graspable(HandleSize, Grip)
        ;   member(hook(T, K), State),
            sizes(View, State, Grasp, K, HookBox, HookSize),
            member(Literal-Meaning, [attached_end(H, K, E)-attached_end(HandleBox, HookBox, E),
                                     attached_side(H, K, S)-attached_side(HandleBox, HookBox, S),
                                     fits_across(K, U)-fits_across(HookSize, HandleSize, FreeSize)])
        ;   findall(B, ( member(part_of(P, T), State), frame_box(View, P, B) ), Boxes),
            Literal-Meaning = away_from(T, cube)-away_from(Boxes, Cube)
        )
    ;   member(part_of(A, T), State),
        sizes(View, State, 1, A, _, SizeA),
        (   member(part_of(B, T), State), B \== A, sizes(View, State, 1, B, _, SizeB)
        ;   B = U, SizeB = FreeSize
        ),
        member(Name, [narrower, wider, longer, shorter]),
        Literal =.. [Name, A, B], Meaning =.. [Name, SizeA, SizeB]
    ;   member(part_of(P, _), State),
        frame_box(View, P, Box),
        member(Literal-Meaning, [touching(P, cube, F)-touching(Box, Cube, F),
                                 in_free_space(P, U)-in_free_space(Box, Free)])
    ).

% sizes(+View, +State, +Grasp, +Part, -OwnBox, -Size): a part's box in the frame of its tool's Grasp, and its
% size.
sizes(View, State, Grasp, Part, Own, Size) :-
    tool_frame_box(View, Grasp, Part, Own),
    ( memberchk(handle(_, Part), State) -> Role = handle ; Role = hook ),
    part_of_size(Role, Own, Size).

part_of_size(Role, Box, size(L, W)) :- part_size(Role, Box, size(LE, WE)), L is LE, W is WE.

:- begin_tests(readings).

test(check_and_clpr_accept_the_same_boxes) :-
    set_random(seed(1)),
    findall(Functor-Holds,
            ( between(1, 4000, _),
              ( maybe(0.3) -> random_contact(Literal) ; random_literal(Literal) ),
              random_slack(Slack),
              meaning(Literal, Slack, Constraints),
              ( satisfied(Constraints) -> Holds = true ; Holds = false ),
              (   convex(Constraints)
              ->  ( \+ \+ post(Constraints) -> Posted = true ; Posted = false ),
                  assertion(Posted-Literal == Holds-Literal)
              ;   true
              ),
              functor(Literal, Functor, _) ),
            Outcomes),
    % every literal both held and failed somewhere, so each comparison was tried both ways
    forall(member(F-_, Outcomes), ( assertion(memberchk(F-true, Outcomes)), assertion(memberchk(F-false, Outcomes)) )).

test(the_compiled_goal_is_the_check) :-
    set_random(seed(2)),
    forall(( between(1, 3000, _), ( maybe(0.3) -> random_contact(Literal) ; random_literal(Literal) ),
             random_slack(Slack) ),
           ( findall(Literal, ( numeric_goal(Literal, Slack, Goal), call(Goal) ), Compiled),
             findall(Literal, holds_with(Literal, Slack), Checked),
             assertion(Compiled == Checked) )).

% Fields still variables, as goal_expansion/2 sees them: the goal, once they are bound, is the check.
test(the_goal_compiled_before_the_numbers_are_known) :-
    set_random(seed(3)),
    forall(( between(1, 2000, _), ( maybe(0.3) -> random_contact(Literal) ; random_literal(Literal) ),
             random_slack(Slack) ),
           ( numbers_to_variables(Literal, Open, Bindings),
             numeric_goal(Open, Slack, Goal),
             findall(Open, ( maplist([V-N]>>(V = N), Bindings), call(Goal) ), Compiled),
             findall(Literal, holds_with(Literal, Slack), Checked),
             assertion(Compiled =@= Checked) )).

test(asking_less_keeps_every_literal) :-
    set_random(seed(4)),
    forall(( between(1, 3000, _), ( maybe(0.3) -> random_contact(Literal) ; random_literal(Literal) ),
             random_slack(slack(C, W)),
             uniform(0.0, C, LessC), uniform(W, 0.01, MoreW),
             holds_with(Literal, slack(C, W)) ),
           assertion(holds_with(Literal, slack(LessC, MoreW)))).

% world.pl takes the first case that holds (narrower, else wider; one face; back, front, middle): with its
% slack they exclude each other, and attached_end and in_tube_depth cover every box.
test(with_one_slack_for_both_the_cases_exclude_each_other) :-
    set_random(seed(5)),
    tolerance(T),
    forall(( between(1, 4000, _), ( maybe(0.3) -> random_contact(Literal) ; random_literal(Literal) ) ),
           ( findall(Literal, holds_with(Literal, slack(T, T)), Cases),
             length(Cases, N),
             assertion(N =< 1),
             (   ( Literal = attached_end(_, _, _) ; Literal = in_tube_depth(C, U, _), holds_with(in_tube(C, U), _) )
             ->  assertion(N == 1)
             ;   true
             ) )),
    forall(( between(1, 2000, _), random_size(A), random_size(B) ),
           ( assertion(\+ ( holds_with(narrower(A, B), slack(T, T)), holds_with(wider(A, B), slack(T, T)) )),
             assertion(\+ ( holds_with(longer(A, B), slack(T, T)), holds_with(shorter(A, B), slack(T, T)) )) )).

test(what_is_not_convex_is_not_posted, [error(domain_error(convex_comparison, _))]) :-
    meaning(apart(box(0, 0, 1, 1), box(2, 0, 3, 1)), slack(0.005, 0.005), Constraints),
    post(Constraints).

:- end_tests(readings).

% numbers_to_variables(+Term, -Open, -Bindings): Term with a fresh variable for each number in a box or a
% size, and the variable-number pairs that give Term back.
numbers_to_variables(X, V, [V-X]) :- number(X), !.
numbers_to_variables(X, X, []) :- ( var(X) ; atom(X) ), !.
numbers_to_variables(X, Open, Bindings) :-
    X =.. [Name|Args],
    maplist(numbers_to_variables, Args, Opens, Bindingss),
    Open =.. [Name|Opens],
    append(Bindingss, Bindings).

:- begin_tests(world_reading).

% Every literal world.pl states of boxes and sizes is in the abstract state exactly when geometry.pl's
% meaning holds, with the tolerance for both slacks, on the view's boxes.
test(the_abstract_state_is_the_meaning) :-
    set_random(seed(11)),
    tolerance(T),
    findall(Functor-Stated,
            ( between(1, 400, _),
              random_world(World),
              world_view(tube, World, tube, View),
              abstract_state(tube, World, State),
              candidate(World, View, State, Literal, Meaning),
              meaning(Meaning, slack(T, T), _),            % each value in turn
              ( memberchk(Literal, State) -> Stated = true ; Stated = false ),
              ( holds_with(Meaning, slack(T, T)) -> Meant = true ; Meant = false ),
              assertion(Stated-Literal == Meant-Literal),
              functor(Literal, Functor, _) ),
            Outcomes),
    forall(member(F-_, Outcomes), ( assertion(memberchk(F-true, Outcomes)), assertion(memberchk(F-false, Outcomes)) )).

:- end_tests(world_reading).

% random_held_scene(-X_WU, -Objects, -Cube): the tube, the cube and tool_1 (held), in U; Cube the cube's
% object, for posing the tool against it.
random_held_scene(X_WU, [Tube, Cube, Tool], Cube) :-
    random_tube(Tube), random_cube(Tube, Cube),
    random_tool(tool_1, Tool),
    random_tube_pose(X_WU).

in_world(X_WU, Objects, world(Placed, [held(tool_1, 1)], Gripper)) :-
    gripper(Gripper),
    maplist(placed(X_WU), Objects, Placed).

% with_tool_at(+Objects, +Pose, -Moved): the objects with tool_1 at Pose in U.
with_tool_at(Objects, Pose, Moved) :- maplist(moved_to(Pose), Objects, Moved).

moved_to(Pose, tool(tool_1, _, Handle, Hooks), tool(tool_1, Pose, Handle, Hooks)) :- !.
moved_to(_, Object, Object).

% The literals the solver takes for tool_1: its parts' placement and the action's constraints.
solver_literal(View, Literal) :-
    findall(K, ( between(1, 2, N), atom_concat(tool_1_hook_, N, K), frame_box(View, K, _) ), Hooks),
    (   member(Part, [tool_1_grasp_1|Hooks]),
        member(Literal, [touching(Part, cube, back), touching(Part, cube, front), touching(Part, cube, left),
                         touching(Part, cube, right), in_free_space(Part, tube)])
    ;   member(Literal, [between_walls(tool_1, tube), before_back_wall(tool_1, tube),
                         beside(tool_1_grasp_1, cube, tube)])
    ).

% holds_at(+View, +State, +Slack, +Literal): Literal's meaning holds with Slack on the view's boxes in U
% (the whole tool's is the box around its parts).
holds_at(View, State, Slack, Literal) :-
    view_meaning(View, State, Literal, Meaning),
    holds_with(Meaning, Slack).

view_meaning(View, _, touching(P, C, Face), touching(PB, CB, Face)) :- frame_box(View, P, PB), frame_box(View, C, CB).
view_meaning(View, _, in_free_space(P, U), in_free_space(PB, F)) :- frame_box(View, P, PB), free_space_box(View, U, F).
view_meaning(View, _, between_walls(T, U), between_walls(B, F)) :- tool_box(View, T, B), free_space_box(View, U, F).
view_meaning(View, _, before_back_wall(T, U), before_back_wall(B, F)) :- tool_box(View, T, B), free_space_box(View, U, F).
view_meaning(View, State, beside(H, C, U), beside(HB, CB, Side)) :-
    memberchk(in_tube_side(C, U, Side), State), frame_box(View, H, HB), frame_box(View, C, CB).

tool_box(View, Tool, Box) :-
    findall(B, ( member(Part, [grasp_1, hook_1, hook_2]), atomic_list_concat([Tool, '_', Part], Id),
                 frame_box(View, Id, B) ), [First|Boxes]),
    foldl(around, Boxes, First, Box).

around(box(A0, B0, A1, B1), box(C0, D0, C1, D1), box(E0, F0, E1, F1)) :-
    E0 is min(A0, C0), F0 is min(B0, D0), E1 is max(A1, C1), F1 is max(B1, D1).

:- begin_tests(solver_reading).

% The solver's pose, the tool put there square to the tube, meets every literal it kept with the solver's
% slack (to rounding), and so world.pl states each placement literal of them.
test(the_pose_makes_the_kept_literals_hold) :-
    set_random(seed(21)),
    tolerance(T),
    findall(Kept,
            ( between(1, 1500, _),
              random_held_scene(X_WU, Objects0, _),
              uniform(-0.6, -0.25, TX), uniform(-0.5, 0.5, TY), uniform(-pi, pi, TYaw),
              with_tool_at(Objects0, pose(TX, TY, TYaw), Objects),
              in_world(X_WU, Objects, World),
              world_view(tube, World, tube, View),
              findall(L, ( solver_literal(View, L), maybe(0.3) ), Literals),
              solve_placement(View, tool_1, Literals, pose(X, Y, Dropped)),
              with_tool_at(Objects, pose(X, Y, 0.0), MovedObjects),
              in_world(X_WU, MovedObjects, Moved),
              world_view(tube, Moved, tube, MovedView),
              abstract_state(tube, Moved, State),
              subtract(Literals, Dropped, Kept),
              Rounding is T - 1.0e-9,
              forall(member(L, Kept),
                     (   assertion(holds_at(MovedView, State, slack(Rounding, 1.0e-9), L)),
                         (   vocabulary:world_literal(L) -> assertion(memberchk(L, State)) ; true )
                     )) ),
            Kepts),
    % the solver kept contacts often enough for the test to mean something
    aggregate_all(count, ( member(K, Kepts), memberchk(touching(_, _, _), K) ), Touching),
    assertion(Touching > 100).

% The solver drops nothing from a set of literals that a pose meets with its slack: the tool square to
% the tube with a part against a face of the cube, each literal that holds there, asked from the table.
test(a_set_some_pose_meets_is_kept_whole) :-
    set_random(seed(22)),
    tolerance(T),
    Witness is T + 1.0e-6,
    findall(Literals,
            ( between(1, 1500, _),
              random_held_scene(X_WU, Objects0, Cube),
              member(Tool0, Objects0), Tool0 = tool(tool_1, _, _, _),
              posed_against(Tool0, Cube, Pose),
              with_tool_at(Objects0, Pose, AtWitness),
              in_world(X_WU, AtWitness, WitnessWorld),
              world_view(tube, WitnessWorld, tube, WitnessView),
              abstract_state(tube, WitnessWorld, WitnessState),
              findall(L, ( solver_literal(WitnessView, L),
                           holds_at(WitnessView, WitnessState, slack(Witness, 1.0e-9), L) ), Literals),
              Literals \== [],
              uniform(-0.6, -0.25, TX), uniform(-0.5, 0.5, TY), uniform(-pi, pi, TYaw),
              with_tool_at(Objects0, pose(TX, TY, TYaw), OnTable),
              in_world(X_WU, OnTable, World),
              world_view(tube, World, tube, View),
              random_permutation(Literals, Order),
              solve_placement(View, tool_1, Order, Pose1),
              assertion(Pose1 = pose(_, _, [])) ),
            Sets),
    aggregate_all(count, ( member(S, Sets), memberchk(touching(_, _, _), S) ), Touching),
    assertion(Touching > 100).

:- end_tests(solver_reading).

% posed_against(+Tool, +Cube, -Pose): square to U, a part's side exactly on a face of the cube.
posed_against(tool(_, _, Handle, Hooks), cube(_, pose(CX, CY, _), box(C0, D0, C1, D1)), pose(X, Y, 0.0)) :-
    random_member(box(A0, B0, A1, B1), [Handle|Hooks]),
    CX0 is CX + C0, CX1 is CX + C1, CY0 is CY + D0, CY1 is CY + D1,
    random_member(Face, [back, front, left, right]),
    face_pose(Face, A0, B0, A1, B1, CX0, CY0, CX1, CY1, 0.0, X, Y).

% random_design_case(-VersionSpace, -Scene, -Limits): a clause of random literals (h_g some of h_s's), a
% scene and the design's limits, each at random.
random_design_case(version_space(clause(Head, Hs, Types), [Hg], [], []), Scene, Limits) :-
    Head = tool_pose(H, K, C, T),
    Types = [H-handle, K-hook, C-cube, T-tube],
    some(0.15, [attached_end(H, K, _), attached_side(H, K, _), in_tube_side(C, T, _), attached_side(H, K, left),
                narrower(K, H), wider(K, H), narrower(H, K), longer(H, K), shorter(K, H), narrower(H, T),
                shorter(K, T), longer(H, T), narrower(K, T), fits_across(K, T), touching(K, C, back),
                touching(K, C, _), touching(H, C, _), in_free_space(H, T), in_free_space(K, T), in_tube(C, T),
                attached_end(H, K, middle), in_tube_depth(C, T, _)], Hs),
    some(0.5, Hs, Hg),
    uniform(0.15, 0.35, Length), uniform(0.07, 0.16, Width), uniform(0.01, 0.06, Size0),
    Size is min(Size0, Width - 0.01),
    random_member(Side, [left, right]), uniform(0.0, 0.2, Depth0), Depth is min(Depth0, Length - Size - 0.001),
    Scene = scene(Length, Width, Size, Side, Depth),
    uniform(0.03, 0.05, Opening), uniform(0.004, 0.012, FingerMargin), uniform(0.05, 0.15, Outside),
    uniform(0.005, 0.02, Thickness), uniform(0.002, 0.02, MinWidth), uniform(0.0, 0.006, Clearance),
    uniform(0.0005, 0.0045, Margin),
    Limits = limits(Opening, FingerMargin, Outside, Thickness, MinWidth, Clearance, Margin).

situation_literal(Literal) :- vocabulary:literal_kind(Literal, situation).

% some(+P, +List, -Some): each element of List kept with probability P, in order.
some(_, [], []).
some(P, [X|Xs], Some) :- ( maybe(P) -> Some = [X|Rest] ; Some = Rest ), some(P, Xs, Rest).

% perceived_design(+Scene, +Tool, +Placement, +Error, -World): the designed tool where the design puts it,
% the tube (walls 0.012 thick) and the cube, every coordinate of every box off by up to Error, in
% world.pl's terms (W the tube's frame).
perceived_design(scene(Length, Width, Size, Side, Depth), tool(L, W, _, [hook(HookSide, At, K, V)]),
                 placement(X, Y), Error, world(Objects, [held(tool, 1)], Gripper)) :-
    Half is Width / 2, Outer is Half + 0.012, Back is Length + 0.012, NHalf is -Half, NOuter is -Outer,
    CX1 is Depth + Size,
    (   Side == left -> CY1 = Half, CY0 is Half - Size ; CY0 = NHalf, CY1 is CY0 + Size ),
    HX0 is X - L / 2, HX1 is X + L / 2, HY0 is Y - W / 2, HY1 is Y + W / 2,
    KX0 is HX1 - At - V / 2, KX1 is HX1 - At + V / 2,
    (   HookSide == left -> KY0 = HY1, KY1 is HY1 + K ; KY1 = HY0, KY0 is HY0 - K ),
    maplist(off(Error), [tube(tube, box(0.0, NOuter, Back, Outer), box(0.0, NHalf, Length, Half)),
                         cube(cube, box(Depth, CY0, CX1, CY1)),
                         tool(tool, none, box(HX0, HY0, HX1, HY1), [box(KX0, KY0, KX1, KY1)])], Perceived),
    maplist(aligned_object, Perceived, Objects),
    gripper(Gripper).

off(Error, box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :- !,
    maplist(nudged(Error), [X0, Y0, X1, Y1], [A0, B0, A1, B1]).
off(Error, Term, Off) :-
    compound(Term), !,
    Term =.. [Name|Args], maplist(off(Error), Args, Offs), Off =.. [Name|Offs].
off(_, Term, Term).

nudged(Error, X, Y) :- uniform(-Error, Error, E), Y is X + E.

:- begin_tests(design_reading).

% The design keeps each literal by its margin: on the designed tool's boxes each structural and placement
% literal of the clause holds with the design's slack (to its micrometres), and perceived with every
% coordinate off by a tenth of the margin (a size, the difference of two, by a fifth; a comparison's two
% sides less than the margin together), world.pl states it. (Scene literals are the configuration's,
% which the design judges against the free space, not the tube's outer box.)
test(a_design_keeps_its_literals_by_its_margin) :-
    set_random(seed(31)),
    tolerance(T),
    findall(Design,
            ( between(1, 150, _),
              random_design_case(VS, Scene, Limits),
              design_tool(VS, Scene, Limits, Design),
              Design = design(Tool, _, Placement, _),
              VS = version_space(clause(Head, Hs, _), _, _, _),
              copy_term(Head-Hs, tool_pose(tool_grasp_1, tool_hook_1, cube, tube)-Literals0),
              exclude(situation_literal, Literals0, Literals),
              arg(7, Limits, Margin),
              Clearly is T + Margin - 1.0e-5, Within is T - Margin + 1.0e-5,
              perceived_design(Scene, Tool, Placement, 0.0, Exact),
              world_view(tube, Exact, tube, View),
              abstract_state(tube, Exact, ExactState),
              forall(member(L, Literals),
                     assertion(( candidate(Exact, View, ExactState, L, Meaning),
                                 holds_with(Meaning, slack(Clearly, Within)) ))),
              Error is Margin / 10,
              perceived_design(Scene, Tool, Placement, Error, Perceived),
              abstract_state(tube, Perceived, State),
              forall(member(L, Literals), assertion(memberchk(L, State))) ),
            Designs),
    length(Designs, N),
    assertion(N > 60).

:- end_tests(design_reading).
