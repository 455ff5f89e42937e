/*  The world model: primitive states in, abstract state out.

    Perception's record (systems/primitive_states.py) is asserted here as facts, replaced as a whole at
    each update by replace_objects/2. The abstract state is derived from those facts as ground literals
    (section 3 of the paper). Conventions (docs/conventions.md): W frame, metres; the tube's axis is x and
    its mouth is at its minimum x; back = +x, front = -x, left = +y, right = -y.

    Every numeric comparison goes through the perception tolerance, stated once in tolerance/1. The literals
    the abstract state can hold, and the words they take, are prolog/vocabulary.pl's.
*/
:- module(world, [
    tolerance/1,
    replace_objects/2,
    abstract_state/1,
    holds/1,
    known_object/1,
    must_be_known_object/1,
    % primitive facts
    cube/1, tube/1, tool/1, part_of/2, handle/2, hook/2, box/5, free_space/5,
    % derived literals
    in_tube/2, in_tube_side/3, in_tube_depth/3, depth_in_tube/3, out_of_tube/2,
    attached_end/3, attached_side/3,
    narrower/2, wider/2, longer/2, shorter/2, fits_across/2,
    touching/3, in_free_space/2, away_from/2,
    gripping/1, gripper_empty/0
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(vocabulary).

%!  tolerance(-Metres) is det.
%   How far apart two perceived coordinates may be and still count as the same place. Every
%   comparison below uses it; nothing else in the abstract layer states a tolerance of its own.
tolerance(0.005).


/* ---------------------------------------------------------------------------------------------
   Primitive facts
   --------------------------------------------------------------------------------------------- */

%   cube(Cube): Cube is the cube to retrieve.
%   tube(Tube): Tube is the tube the cube lies in.
%   tool(Tool): Tool is a candidate tool lying in the scene.
%   part_of(Part, Tool): Part (a handle or a hook) belongs to Tool.
%   handle(Tool, Handle): Handle is Tool's handle, named <Tool>_handle.
%   hook(Tool, Hook): Hook is one of Tool's hooks, named <Tool>_hook_<N>, N = 1, 2, ... in record order.
%   box(Id, Xmin, Ymin, Xmax, Ymax): the axis-aligned footprint of an object or part, metres in W.
%   free_space(Tube, Xmin, Ymin, Xmax, Ymax): the inner floor area between the tube's walls.
%   held(Tool): the gripper holds Tool (the record's held_tool).
:- dynamic cube/1, tube/1, tool/1, part_of/2, handle/2, hook/2, box/5, free_space/5, held/1.

%!  replace_objects(+Objects, +HeldTools) is det.
%   Replaces every primitive fact by those of Objects, the record's objects, each one of
%       cube(Id, box(Xmin, Ymin, Xmax, Ymax))
%       tube(Id, Box, FreeSpaceBox)
%       tool(Id, Box, HandleBox, HookBoxes)
%   HeldTools is [] or [Tool], the tool in the gripper. A hook is given by its box alone: where it is
%   attached (attached_end/3, attached_side/3) is derived from the boxes. The whole input is checked
%   before anything is retracted, so a malformed record leaves the previous world in place.
replace_objects(Objects, HeldTools) :-
    must_be(list, Objects),
    must_be(list, HeldTools),
    maplist(check_object_term, Objects),
    check_held_tools(HeldTools, Objects),
    forget_primitive_facts,
    maplist(assert_object, Objects),
    forall(member(Tool, HeldTools), assertz(held(Tool))).

% check_object_term(Term): Term is an object term of replace_objects/2, or a type error names it.
check_object_term(Term) :-
    (   object_term(Term)
    ->  true
    ;   type_error(object_term, Term)
    ).

% object_term(Term): Term has the shape of a cube, tube or tool of replace_objects/2.
object_term(cube(Id, Box)) :- atom(Id), box_term(Box).
object_term(tube(Id, Box, Free)) :- atom(Id), box_term(Box), box_term(Free).
object_term(tool(Id, Box, Handle, Hooks)) :-
    atom(Id), box_term(Box), box_term(Handle), is_list(Hooks), maplist(box_term, Hooks).

% box_term(Box): Box is box(Xmin, Ymin, Xmax, Ymax) of numbers, min below max.
box_term(box(X0, Y0, X1, Y1)) :-
    maplist(number, [X0, Y0, X1, Y1]),
    X0 < X1,
    Y0 < Y1.

% check_held_tools(HeldTools, Objects): at most one tool is held, and it is one of Objects.
check_held_tools(HeldTools, Objects) :-
    (   HeldTools = [_, _|_]
    ->  domain_error(at_most_one_held_tool, HeldTools)
    ;   forall(member(Tool, HeldTools), must_be_listed_tool(Tool, Objects))
    ).

must_be_listed_tool(Tool, Objects) :-
    (   memberchk(tool(Tool, _, _, _), Objects)
    ->  true
    ;   existence_error(tool, Tool)
    ).

% forget_primitive_facts: the world is empty.
forget_primitive_facts :-
    retractall(cube(_)), retractall(tube(_)), retractall(tool(_)),
    retractall(part_of(_, _)), retractall(handle(_, _)), retractall(hook(_, _)),
    retractall(box(_, _, _, _, _)), retractall(free_space(_, _, _, _, _)), retractall(held(_)).

% assert_object(Term): the facts of one object term; a tool's parts are named here.
assert_object(cube(Id, Box)) :-
    assertz(cube(Id)),
    assert_box(Id, Box).
assert_object(tube(Id, Box, box(X0, Y0, X1, Y1))) :-
    assertz(tube(Id)),
    assert_box(Id, Box),
    assertz(free_space(Id, X0, Y0, X1, Y1)).
assert_object(tool(Id, Box, HandleBox, HookBoxes)) :-
    assertz(tool(Id)),
    assert_box(Id, Box),
    atom_concat(Id, '_handle', Handle),
    assert_part(Id, Handle, HandleBox),
    assertz(handle(Id, Handle)),
    foldl(assert_hook(Id), HookBoxes, 1, _).

% assert_hook(Tool, Box, N, N1): Tool's N-th hook, <Tool>_hook_<N>, has Box.
assert_hook(Tool, Box, N, N1) :-
    format(atom(Hook), '~w_hook_~d', [Tool, N]),
    assert_part(Tool, Hook, Box),
    assertz(hook(Tool, Hook)),
    N1 is N + 1.

% assert_part(Tool, Part, Box): Part of Tool has Box.
assert_part(Tool, Part, Box) :-
    assertz(part_of(Part, Tool)),
    assert_box(Part, Box).

% assert_box(Id, Box): Id's footprint is Box.
assert_box(Id, box(X0, Y0, X1, Y1)) :-
    assertz(box(Id, X0, Y0, X1, Y1)).

%!  known_object(?Id) is nondet.
%   Id names something in the current world: a cube, a tube, a tool or a tool's part.
known_object(Id) :- cube(Id).
known_object(Id) :- tube(Id).
known_object(Id) :- tool(Id).
known_object(Id) :- part_of(Id, _).


/* ---------------------------------------------------------------------------------------------
   Tolerant comparisons and box geometry
   --------------------------------------------------------------------------------------------- */

% clearly_less(A, B): A is less than B by more than the tolerance.
clearly_less(A, B) :- tolerance(T), A < B - T.

% at_most(A, B): A is not more than B, allowing for the tolerance.
at_most(A, B) :- tolerance(T), A =< B + T.

% about_equal(A, B): A and B are the same within the tolerance.
about_equal(A, B) :- tolerance(T), abs(A - B) =< T.

% overlapping(A0, A1, B0, B1): the intervals [A0, A1] and [B0, B1] share more than the tolerance.
overlapping(A0, A1, B0, B1) :- clearly_less(max(A0, B0), min(A1, B1)).

% within(A0, A1, B0, B1): the interval [A0, A1] lies inside [B0, B1], allowing for the tolerance.
within(A0, A1, B0, B1) :- at_most(B0, A0), at_most(A1, B1).

% centre_x(Id, X), centre_y(Id, Y): the centre of Id's box.
centre_x(Id, X) :- box(Id, X0, _, X1, _), X is (X0 + X1) / 2.
centre_y(Id, Y) :- box(Id, _, Y0, _, Y1), Y is (Y0 + Y1) / 2.

% length_of(Thing, L): a handle's length runs along x, a hook sticks out across it (along y),
% a tube's length is its free space along x.
length_of(Thing, L) :- handle(_, Thing), box(Thing, X0, _, X1, _), L is X1 - X0.
length_of(Thing, L) :- hook(_, Thing), box(Thing, _, Y0, _, Y1), L is Y1 - Y0.
length_of(Thing, L) :- tube(Thing), free_space(Thing, X0, _, X1, _), L is X1 - X0.

% width_of(Thing, W): the extent across the length: y for a handle, x for a hook, y of a tube's free space.
width_of(Thing, W) :- handle(_, Thing), box(Thing, _, Y0, _, Y1), W is Y1 - Y0.
width_of(Thing, W) :- hook(_, Thing), box(Thing, X0, _, X1, _), W is X1 - X0.
width_of(Thing, W) :- tube(Thing), free_space(Thing, _, Y0, _, Y1), W is Y1 - Y0.


/* ---------------------------------------------------------------------------------------------
   The cube and the tube
   --------------------------------------------------------------------------------------------- */

%   The cube's situation is judged against the tube's outer box: its mouth is the box's minimum x and
%   its axis the box's middle in y. (The free space is for what fits between the walls.)

%   in_tube(Cube, Tube): the cube's centre lies within the tube.
in_tube(Cube, Tube) :-
    cube(Cube), tube(Tube),
    centre_x(Cube, X), centre_y(Cube, Y),
    box(Tube, TX0, TY0, TX1, TY1),
    X >= TX0, X =< TX1, Y >= TY0, Y =< TY1.

%   in_tube_side(Cube, Tube, Side): the cube, in the tube, lies left (+y) or right (-y) of its axis.
in_tube_side(Cube, Tube, Side) :-
    in_tube(Cube, Tube),
    centre_y(Cube, Y),
    centre_y(Tube, Axis),
    (   clearly_less(Axis, Y) -> Side = left
    ;   clearly_less(Y, Axis) -> Side = right
    ).

%   depth_in_tube(Cube, Tube, Depth): the cube, in the tube, has its front face Depth metres behind the
%   mouth. A number for the constraint solver and the learner, so not part of the abstract state.
depth_in_tube(Cube, Tube, Depth) :-
    in_tube(Cube, Tube),
    box(Cube, CX0, _, _, _),
    box(Tube, Mouth, _, _, _),
    Depth is CX0 - Mouth.

%   in_tube_depth(Cube, Tube, Depth): the cube, in the tube, lies in its front half (shallow) or its
%   back half (deep), judged by the cube's centre.
in_tube_depth(Cube, Tube, Depth) :-
    in_tube(Cube, Tube),
    centre_x(Cube, X),
    centre_x(Tube, Middle),
    (   clearly_less(X, Middle) -> Depth = shallow ; Depth = deep ).

%   out_of_tube(Cube, Tube): the cube's centre is in front of the tube's mouth.
out_of_tube(Cube, Tube) :-
    cube(Cube), tube(Tube),
    centre_x(Cube, X),
    box(Tube, Mouth, _, _, _),
    clearly_less(X, Mouth).


/* ---------------------------------------------------------------------------------------------
   Structural properties of tools
   --------------------------------------------------------------------------------------------- */

%   attached_end(Handle, Hook, End): Hook is fixed to Handle's back end (+x), its front end (-x), or in
%   between (middle), judged by where the hook's box meets the handle's ends.
attached_end(Handle, Hook, End) :-
    handle(Tool, Handle), hook(Tool, Hook),
    box(Handle, HX0, _, HX1, _),
    box(Hook, KX0, _, KX1, _),
    (   at_most(HX1, KX1) -> End = back
    ;   at_most(KX0, HX0) -> End = front
    ;   End = middle
    ).

%   attached_side(Handle, Hook, Side): Hook sticks out of Handle to the left (+y) or the right (-y).
attached_side(Handle, Hook, Side) :-
    handle(Tool, Handle), hook(Tool, Hook),
    centre_y(Handle, HY), centre_y(Hook, KY),
    (   clearly_less(HY, KY) -> Side = left
    ;   clearly_less(KY, HY) -> Side = right
    ).

% compared(A, B): A and B are sized against each other: two parts of one tool, or a part and a tube.
compared(A, B) :- part_of(A, Tool), part_of(B, Tool), A \== B.
compared(A, B) :- part_of(A, _), tube(B).

%   narrower(A, B): A is narrower than B (a part against a part of the same tool, or against the tube's
%   free width).
narrower(A, B) :- compared(A, B), width_of(A, WA), width_of(B, WB), clearly_less(WA, WB).

%   wider(A, B): A is wider than B.
wider(A, B) :- compared(A, B), width_of(A, WA), width_of(B, WB), clearly_less(WB, WA).

%   longer(A, B): A is longer than B; against a tube, longer than its free length (deeper than the tube).
longer(A, B) :- compared(A, B), length_of(A, LA), length_of(B, LB), clearly_less(LB, LA).

%   shorter(A, B): A is shorter than B.
shorter(A, B) :- compared(A, B), length_of(A, LA), length_of(B, LB), clearly_less(LA, LB).

%   fits_across(Hook, Tube): the hook together with its handle's width spans less than the tube's free
%   width, so the handle and that hook can lie side by side between the tube's walls.
fits_across(Hook, Tube) :-
    hook(Tool, Hook), handle(Tool, Handle), tube(Tube),
    length_of(Hook, L), width_of(Handle, W), width_of(Tube, TW),
    clearly_less(L + W, TW).


/* ---------------------------------------------------------------------------------------------
   Spatial properties: where the tool is
   --------------------------------------------------------------------------------------------- */

%   touching(Part, Cube, Face): a part of a tool lies against the cube's Face (back, front, left or
%   right): their facing sides meet within the tolerance and they overlap along that face.
touching(Part, Cube, Face) :-
    part_of(Part, _), cube(Cube),
    box(Part, PX0, PY0, PX1, PY1),
    box(Cube, CX0, CY0, CX1, CY1),
    face_contact(Face, box(PX0, PY0, PX1, PY1), box(CX0, CY0, CX1, CY1)).

% face_contact(Face, PartBox, CubeBox): the part's box meets the cube's box at the cube's Face.
face_contact(back, box(PX0, PY0, _, PY1), box(_, CY0, CX1, CY1)) :-
    about_equal(PX0, CX1), overlapping(PY0, PY1, CY0, CY1).
face_contact(front, box(_, PY0, PX1, PY1), box(CX0, CY0, _, CY1)) :-
    about_equal(PX1, CX0), overlapping(PY0, PY1, CY0, CY1).
face_contact(left, box(PX0, PY0, PX1, _), box(CX0, _, CX1, CY1)) :-
    about_equal(PY0, CY1), overlapping(PX0, PX1, CX0, CX1).
face_contact(right, box(PX0, _, PX1, PY1), box(CX0, CY0, CX1, _)) :-
    about_equal(PY1, CY0), overlapping(PX0, PX1, CX0, CX1).

%   in_free_space(Part, Tube): a part of a tool is in the tube's free space: between its side walls,
%   with its back end past the mouth and not beyond the back wall.
in_free_space(Part, Tube) :-
    part_of(Part, _), tube(Tube),
    box(Part, _, PY0, PX1, PY1),
    free_space(Tube, FX0, FY0, FX1, FY1),
    within(PY0, PY1, FY0, FY1),
    clearly_less(FX0, PX1),
    at_most(PX1, FX1).

%   away_from(Tool, Cube): no part of the tool is within the tolerance of the cube.
away_from(Tool, Cube) :-
    tool(Tool), cube(Cube),
    forall(part_of(Part, Tool), apart(Part, Cube)).

% apart(A, B): the boxes of A and B are separated by more than the tolerance along x or along y.
apart(A, B) :-
    box(A, AX0, AY0, AX1, AY1),
    box(B, BX0, BY0, BX1, BY1),
    (   clearly_less(AX1, BX0) ; clearly_less(BX1, AX0)
    ;   clearly_less(AY1, BY0) ; clearly_less(BY1, AY0)
    ),
    !.

%   gripping(Tool): the robot's gripper holds Tool.
gripping(Tool) :- held(Tool).

%   gripper_empty: the robot's gripper holds nothing.
gripper_empty :- \+ held(_).

/* ---------------------------------------------------------------------------------------------
   The abstract state
   --------------------------------------------------------------------------------------------- */

%!  abstract_state(-Literals) is det.
%   Literals is the sorted list of every ground literal that holds in the current world.
abstract_state(Literals) :-
    findall(Literal, (world_literal(Literal), call(Literal)), All),
    sort(All, Literals).

%!  holds(+Literal) is semidet.
%   Literal holds in the current world. Raises an error if Literal is not a world literal or names an
%   object the world does not know, rather than quietly failing.
holds(Literal) :-
    must_be(callable, Literal),
    (   world_literal(Literal)
    ->  true
    ;   domain_error(world_literal, Literal)
    ),
    forall(object_argument(Literal, Id), must_be_known_object(Id)),
    call(Literal).

% object_argument(Literal, Id): Id, an argument of Literal, must name an object (it is not a value
% such as back or left).
object_argument(Literal, Id) :-
    Literal =.. [_|Args],
    member(Id, Args),
    atom(Id),
    \+ qualitative_value(Id).

%!  must_be_known_object(+Id) is det.
%   Id names an object of the current world, or an existence error names it.
must_be_known_object(Id) :-
    (   known_object(Id)
    ->  true
    ;   existence_error(object, Id)
    ).
