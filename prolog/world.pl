/*  The world model: primitive states in, abstract state out (section 3 of the paper).

    A world is a term, perception's record as the translator passes it, never asserted facts:

        world(Objects, HeldTools, gripper(MaxOpening, Margin))

    Objects, each with its pose X_WO = pose(X, Y, Yaw) in the table plane (metres, radians about W's z) and
    its boxes box(Xmin, Ymin, Xmax, Ymax) in its own frame O (docs/conventions.md):
        cube(Id, Pose, Extent)                O at the cube's centre;
        tube(Id, Pose, Outer, Free)           O at the middle of the mouth, +x along the axis into the tube;
                                              Outer its footprint, Free its inner floor;
        wall(Id, Pose, Extent)                the reach task's low block, O at its footprint's centre;
        zone(Id, Pose, Extent)                the reach task's zone drawn on the table, O at its centre, +x
                                              the way away from the robot;
        tool(Id, Pose, Handle, Hooks)         the tool's own frame T (docs/conventions.md: +x along the
                                              handle towards the end its hooks are nearer), +y its left;
                                              Hooks a list of boxes.
    HeldTools is [] or [held(Tool, Grasp)]: the tool in the gripper and the grasp it is held in. The
    gripper's fingertips are at most MaxOpening - Margin apart (its joints' full opening less the
    fingertips' overlap).

    A grasp is the end of the handle the hand takes: grasp 1 the hand near T's -x end, grasp 2 near its +x
    end. Each grasp has a frame of its own, T itself for grasp 1 and T turned half a turn for grasp 2, whose
    +x (its back end) runs away from the hand. A tool offers both grasps, so it has a handle object for each,
    <Tool>_grasp_1 and <Tool>_grasp_2 (grasp_name/3): every literal about a handle is stated for its grasp,
    attached_end(<Tool>_grasp_2, Hook, back) meaning that the hook is at the end away from the hand when the
    hand takes the handle near T's +x end. Hooks are <Tool>_hook_<N>, N = 1, 2, ... in the record's order,
    whatever the grasp.

    Every call takes the task (task.pl). Its place (task:task_place/2: the tube, the reach task's zone) is
    the frame U of the situation and the placement literals.

    Structural literals compare boxes in the grasp's frame (a tube's in the tube's), so they hold at any
    pose. Situation and placement literals compare boxes in U (the first object of the task's place kind in
    the record; W if there is none): the corners of every object and part are mapped into U and bounded, so
    back (+x), front, left (+y), right and depth are relative to the place's axis at any yaw. The situation
    literals are the task's (task:task_situation/5), each about a cube.

    What each literal means in numbers is prolog/geometry.pl's (the situation literals' stated in the task's
    module as its clauses), read here with the perception tolerance, stated once in tolerance/1, as both
    slacks. The literals the abstract state can hold, and the words they take, are prolog/vocabulary.pl's.
*/
:- module(world, [
    tolerance/1,
    abstract_state/3,
    holds/3,
    world_view/4,
    view_task/2,
    view_state/2,
    known_object/2,
    grasp_name/3,
    frame_box/3,
    tool_frame_box/4,
    free_space_box/3,
    tool_frame_pose/3,
    aligned_object/2
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(yall)).
:- use_module(vocabulary).
:- use_module(geometry, [numeric_goal/3, part_size/3, meaning/3, satisfied/1]).
:- use_module(task, [task_place/2, task_situation/5]).

:- set_prolog_flag(optimise, true).    % arithmetic compiled in line: the world is recomputed at every look

%!  tolerance(-Metres) is det.
%   How far apart two perceived coordinates may be and still count as the same place. The literals'
%   meanings (geometry.pl) are read with it here, in solver.pl and in design.pl; nothing else in the
%   abstract layer states a tolerance of its own.
tolerance(0.005).


/* ---------------------------------------------------------------------------------------------
   The numeric meaning of the literals
   --------------------------------------------------------------------------------------------- */

% meets(Literal): Literal, with boxes and sizes in place of its objects, holds with the tolerance for both
% slacks: geometry.pl's meaning, compiled here into arithmetic (the world is judged anew at every look).
goal_expansion(meets(Literal), Goal) :-
    tolerance(T),
    numeric_goal(Literal, slack(T, T), Goal).

% size_of(Role, Box, Size): the size of a part (or a free space) of that Role, geometry:part_size/3
% evaluated in line.
goal_expansion(size_of(Role, Box, size(Length, Width)), (Box = Template, Length is L, Width is W)) :-
    atom(Role),
    part_size(Role, Template, size(L, W)).


/* ---------------------------------------------------------------------------------------------
   The world term and its view in the place's frame
   --------------------------------------------------------------------------------------------- */

%   A view is the world compiled once for the literals of a task:
%       view(Task, Cubes, Tubes, Areas, Tools, Held, Grip)
%   Cubes   [cube(Id, Box)], Box in U;
%   Tubes   [tube(Id, Outer, Free, size(Length, Width))], Outer and Free in U, the size the free space's;
%   Areas   [area(Kind, Id, Box)], the walls and the zones (Kind wall or zone), Box in U;
%   Tools   [tool(Id, PoseU, Parts)], PoseU X_UT; Parts [part(Name, Role, OwnBox, Box, size(Length,
%           Width))], Role grasp(1), grasp(2) (the handle in each grasp, those two first) or hook, OwnBox
%           in T and Box in U (the sizes the size literals compare);
%   Held    [] or [held(Tool, Grasp)]; Grip the widest handle the fingertips close on (MaxOpening -
%           Margin).

%!  world_view(+Task, +World, ?Place, -View) is det.
%   View is World in the frame of Place, an object of Task's place kind (unbound: the first of the record,
%   or W if it has none). A malformed World raises an error that names the part at fault.
world_view(Task, World, Place, view(Task, Cubes, Tubes, Areas, Tools, Held, Grip)) :-
    check_world(World),
    World = world(Objects, Held, gripper(Opening, Margin)),
    Grip is Opening - Margin,
    task_place(Task, Kind),
    frame_of(Objects, Kind, Place, Frame),
    view_objects(Objects, Frame, Cubes-Tubes-Areas-Tools).

% frame_of(Objects, Kind, Place, Frame): Frame is inverse(Cos, Sin, X, Y, Yaw) of the pose X_WU of Place,
% an object of Kind.
frame_of(Objects, Kind, Place, inverse(C, S, X, Y, Yaw)) :-
    (   member(Object, Objects), functor(Object, Kind, _), arg(1, Object, Place)
    ->  arg(2, Object, pose(X, Y, Yaw))
    ;   var(Place)
    ->  X = 0.0, Y = 0.0, Yaw = 0.0
    ;   existence_error(Kind, Place)
    ),
    C is cos(Yaw), S is sin(Yaw).

% view_objects(Objects, Frame, Cubes-Tubes-Areas-Tools): the view's entries, in the record's order.
view_objects([], _, []-[]-[]-[]).
view_objects([Object|Objects], Frame, Entries) :-
    view_object(Object, Frame, Entries, Rest),
    view_objects(Objects, Frame, Rest).

% view_object(Object, Frame, Cubes-Tubes-Areas-Tools, Rest): the view's entry for Object, in front of Rest.
view_object(cube(Id, Pose, Extent), Frame, [cube(Id, Box)|Cs]-Us-As-Ts, Cs-Us-As-Ts) :-
    in_frame(Frame, Pose, Inverse),
    mapped_box(Inverse, Extent, Box).
view_object(tube(Id, Pose, Outer, Free), Frame, Cs-[tube(Id, OuterU, FreeU, Size)|Us]-As-Ts, Cs-Us-As-Ts) :-
    in_frame(Frame, Pose, Inverse),
    mapped_box(Inverse, Outer, OuterU),
    mapped_box(Inverse, Free, FreeU),
    size_of(tube, Free, Size).
view_object(wall(Id, Pose, Extent), Frame, Cs-Us-[area(wall, Id, Box)|As]-Ts, Cs-Us-As-Ts) :-
    in_frame(Frame, Pose, Inverse),
    mapped_box(Inverse, Extent, Box).
view_object(zone(Id, Pose, Extent), Frame, Cs-Us-[area(zone, Id, Box)|As]-Ts, Cs-Us-As-Ts) :-
    in_frame(Frame, Pose, Inverse),
    mapped_box(Inverse, Extent, Box).
view_object(tool(Id, Pose, Handle, Hooks), Frame, Cs-Us-As-[tool(Id, PoseU, Parts)|Ts], Cs-Us-As-Ts) :-
    in_frame(Frame, Pose, Inverse),
    Inverse = pose_in(_, _, X, Y, Yaw),
    PoseU = pose(X, Y, Yaw),
    grasp_name(Id, 1, Grasp1),
    grasp_name(Id, 2, Grasp2),
    mapped_box(Inverse, Handle, HandleU),
    size_of(handle, Handle, HandleSize),
    hook_parts(Hooks, 1, Id, Inverse, HookParts),
    Parts = [part(Grasp1, grasp(1), Handle, HandleU, HandleSize),
             part(Grasp2, grasp(2), Handle, HandleU, HandleSize)|HookParts].

%!  grasp_name(?Tool, ?Grasp, ?Name) is det.
%   Name is the handle object of Tool in Grasp (1 or 2): <Tool>_grasp_<Grasp>. With Name bound, Tool and
%   Grasp are read off it.
grasp_name(Tool, Grasp, Name) :-
    (   atom(Name)
    ->  sub_atom(Name, Before, _, 0, Suffix),
        atom_concat('_grasp_', Digit, Suffix),
        atom_number(Digit, Grasp),
        sub_atom(Name, 0, Before, _, Tool),
        !
    ;   atomic_list_concat([Tool, '_grasp_', Grasp], Name)
    ).

% in_grasp(Grasp, Box_T, Box): a box of T in the frame of Grasp (grasp 2: T turned half a turn).
in_grasp(1, Box, Box).
in_grasp(2, box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :-
    A0 is -X1, B0 is -Y1, A1 is -X0, B1 is -Y0.

% hook_parts(Hooks, N, Tool, X_UT, Parts): the parts of the hooks from the N-th on.
hook_parts([], _, _, _, []).
hook_parts([Own|Hooks], N, Tool, Inverse, [part(Name, hook, Own, Box, Size)|Parts]) :-
    atomic_list_concat([Tool, '_hook_', N], Name),
    mapped_box(Inverse, Own, Box),
    size_of(hook, Own, Size),
    N1 is N + 1,
    hook_parts(Hooks, N1, Tool, Inverse, Parts).

% in_frame(Frame, X_WO, X_UO): the object's pose in U, as pose_in(Cos, Sin, X, Y, Yaw).
in_frame(inverse(C, S, FX, FY, FYaw), pose(X, Y, Yaw), pose_in(OC, OS, UX, UY, UYaw)) :-
    DX is X - FX, DY is Y - FY,
    UX is C * DX + S * DY,
    UY is C * DY - S * DX,
    UYaw is Yaw - FYaw,
    OC is cos(UYaw), OS is sin(UYaw).

% mapped_box(X_UO, Box_O, Box_U): the box around the rectangle Box_O once mapped into U (exact for an
% object aligned with U; the bound of its corners otherwise).
mapped_box(pose_in(C, S, X, Y, _), box(X0, Y0, X1, Y1), box(UX0, UY0, UX1, UY1)) :-
    UX0 is X + min(C * X0, C * X1) + min(-S * Y0, -S * Y1),
    UX1 is X + max(C * X0, C * X1) + max(-S * Y0, -S * Y1),
    UY0 is Y + min(S * X0, S * X1) + min(C * Y0, C * Y1),
    UY1 is Y + max(S * X0, S * X1) + max(C * Y0, C * Y1).

% check_world(World): World is a world term (see the module comment), or an error names what is wrong.
check_world(World) :-
    (   compound(World), World = world(Objects, Held, Gripper)
    ->  true
    ;   type_error(world(objects, held_tools, gripper), World)
    ),
    must_be(list, Objects),
    must_be(list, Held),
    maplist(check_object_term, Objects),
    check_unique_ids(Objects),
    check_held_tools(Held, Objects),
    (   Gripper = gripper(Opening, Margin), number(Opening), number(Margin), Margin < Opening
    ->  true
    ;   type_error(gripper(max_opening, margin), Gripper)
    ).

check_object_term(Term) :-
    (   object_term(Term)
    ->  true
    ;   type_error(object_term, Term)
    ).

% object_term(Term): Term has the shape of a cube, tube, wall, zone or tool of the module comment.
object_term(cube(Id, Pose, Box)) :- atom(Id), pose_term(Pose), box_term(Box).
object_term(tube(Id, Pose, Outer, Free)) :- atom(Id), pose_term(Pose), box_term(Outer), box_term(Free).
object_term(wall(Id, Pose, Box)) :- atom(Id), pose_term(Pose), box_term(Box).
object_term(zone(Id, Pose, Box)) :- atom(Id), pose_term(Pose), box_term(Box).
object_term(tool(Id, Pose, Handle, Hooks)) :-
    atom(Id), pose_term(Pose), box_term(Handle), is_list(Hooks), maplist(box_term, Hooks).

pose_term(pose(X, Y, Yaw)) :- number(X), number(Y), number(Yaw).

% box_term(Box): Box is box(Xmin, Ymin, Xmax, Ymax) of numbers, min below max.
box_term(box(X0, Y0, X1, Y1)) :-
    number(X0), number(Y0), number(X1), number(Y1),
    X0 < X1,
    Y0 < Y1.

check_unique_ids(Objects) :-
    maplist(arg(1), Objects, Ids),
    msort(Ids, Sorted),
    (   append(_, [Id, Id|_], Sorted)
    ->  domain_error(unique_object_ids, Id)
    ;   true
    ).

% check_held_tools(HeldTools, Objects): at most one tool is held, in grasp 1 or 2, and it is one of Objects.
check_held_tools(HeldTools, Objects) :-
    (   HeldTools = [_, _|_]
    ->  domain_error(at_most_one_held_tool, HeldTools)
    ;   forall(member(Held, HeldTools), must_be_held_tool(Held, Objects))
    ).

must_be_held_tool(Held, Objects) :-
    (   Held = held(Tool, Grasp), memberchk(Grasp, [1, 2])
    ->  must_be_listed_tool(Tool, Objects)
    ;   type_error(held(tool, grasp), Held)
    ).

must_be_listed_tool(Tool, Objects) :-
    (   memberchk(tool(Tool, _, _, _), Objects)
    ->  true
    ;   existence_error(tool, Tool)
    ).

%!  aligned_object(+Boxes, -Object) is det.
%   Object is the object term of an object lying square to W (yaw 0) that Boxes gives by its boxes in W:
%   cube(Id, Box), tube(Id, Box, FreeBox) or tool(Id, Outline, HandleBox, HookBoxes) (the outline is the
%   parts' and is not needed). For scenes written in W's coordinates (the design's tests, the learning
%   oracle).
aligned_object(cube(Id, Box), cube(Id, pose(X, Y, 0.0), Extent)) :-
    centred(Box, X, Y, Extent).
aligned_object(tube(Id, box(X0, Y0, X1, Y1), Free), tube(Id, pose(X0, Y, 0.0), Outer, FreeU)) :-
    Y is (Y0 + Y1) / 2,
    shifted(X0, Y, box(X0, Y0, X1, Y1), Outer),
    shifted(X0, Y, Free, FreeU).
aligned_object(tool(Id, _, Handle, Hooks), tool(Id, pose(X, Y, 0.0), HandleT, HooksT)) :-
    centred(Handle, X, Y, HandleT),
    maplist(shifted(X, Y), Hooks, HooksT).

centred(Box, X, Y, Centred) :-
    Box = box(X0, Y0, X1, Y1),
    X is (X0 + X1) / 2, Y is (Y0 + Y1) / 2,
    shifted(X, Y, Box, Centred).

shifted(X, Y, box(X0, Y0, X1, Y1), box(A0, B0, A1, B1)) :-
    A0 is X0 - X, B0 is Y0 - Y, A1 is X1 - X, B1 is Y1 - Y.

%!  view_task(+View, -Task) is det.
%   Task is the task the view is of.
view_task(view(Task, _, _, _, _, _, _), Task).

%!  known_object(+View, ?Id) is nondet.
%   Id names something of the view: a cube, a tube, a wall, a zone, a tool or a tool's part.
known_object(view(_, Cubes, _, _, _, _, _), Id) :- member(cube(Id, _), Cubes).
known_object(view(_, _, Tubes, _, _, _, _), Id) :- member(tube(Id, _, _, _), Tubes).
known_object(view(_, _, _, Areas, _, _, _), Id) :- member(area(_, Id, _), Areas).
known_object(view(_, _, _, _, Tools, _, _), Id) :- member(tool(Id, _, _), Tools).
known_object(View, Id) :- part(View, _, Id, _, _, _).

%!  frame_box(+View, +Id, -Box) is semidet.
%   Box is the cube's, a wall's, a zone's or a part's box in the view's frame U.
frame_box(view(_, Cubes, _, _, _, _, _), Id, Box) :- memberchk(cube(Id, Box), Cubes), !.
frame_box(view(_, _, _, Areas, _, _, _), Id, Box) :- memberchk(area(_, Id, Box), Areas), !.
frame_box(View, Id, Box) :- part(View, _, Id, _, _, Box), !.

%!  tool_frame_box(+View, +Grasp, +Id, -Box) is semidet.
%   Box is a tool's (around all its parts) or a part's box in the frame of the tool's Grasp (1 or 2).
tool_frame_box(view(_, _, _, _, Tools, _, _), Grasp, Id, Box) :-
    memberchk(tool(Id, _, [part(_, _, Handle, _, _), _|Hooks]), Tools),
    !,
    foldl([part(_, _, Own, _, _), B0, B]>>enclosing(Own, B0, B), Hooks, Handle, Own),
    in_grasp(Grasp, Own, Box).
tool_frame_box(View, Grasp, Id, Box) :- part(View, _, Id, _, Own, _), !, in_grasp(Grasp, Own, Box).

enclosing(box(A0, B0, A1, B1), box(C0, D0, C1, D1), box(E0, F0, E1, F1)) :-
    E0 is min(A0, C0), F0 is min(B0, D0), E1 is max(A1, C1), F1 is max(B1, D1).

%!  tool_frame_pose(+View, +Tool, -Pose) is semidet.
%   Pose is pose(X, Y, Yaw), the tool's frame T in the view's frame U.
tool_frame_pose(view(_, _, _, _, Tools, _, _), Tool, Pose) :- memberchk(tool(Tool, Pose, _), Tools).

%!  free_space_box(+View, +Tube, -Box) is semidet.
%   Box is the tube's free space in the view's frame U.
free_space_box(view(_, _, Tubes, _, _, _, _), Tube, Box) :- memberchk(tube(Tube, _, Box, _), Tubes).

% part(View, Tool, Part, Role, OwnBox, Box): Part of Tool, its Role, its box in T and in U.
part(view(_, _, _, _, Tools, _, _), Tool, Part, Role, Own, Box) :-
    member(tool(Tool, _, Parts), Tools),
    member(part(Part, Role, Own, Box, _), Parts).


/* ---------------------------------------------------------------------------------------------
   The literals
   --------------------------------------------------------------------------------------------- */

%!  view_state(+View, -Literals) is det.
%   Literals is the sorted list of every ground literal that holds in View.
view_state(View, Literals) :-
    phrase(state(View), All),
    sort(All, Literals).

%!  abstract_state(+Task, +World, -Literals) is det.
%   Literals is the sorted list of every ground literal of Task that holds in World.
abstract_state(Task, World, Literals) :-
    world_view(Task, World, _, View),
    view_state(View, Literals).

% state(View): the literals, object by object: a grammar, so that none is built twice, its loops written
% out as recursions over the lists (the world is judged anew at every look). Where one literal of a kind
% holds, the next (narrower, then wider) is not tried: geometry.pl's cases of a kind exclude each other.
state(view(Task, Cubes, Tubes, Areas, Tools, Held, Grip)) -->
    gripper_literals(Held),
    tube_literals(Tubes),
    area_literals(Areas),
    cube_literals(Cubes, Task, Tubes, Areas),
    tool_literals(Tools, Cubes, Tubes, Grip).

%   gripping(Tool, Handle): the gripper holds Tool in the grasp of its Handle object; gripper_empty: it holds
%   nothing.
gripper_literals([]) --> [gripper_empty].
gripper_literals([held(Tool, Grasp)]) --> { grasp_name(Tool, Grasp, Handle) }, [gripping(Tool, Handle)].

tube_literals([]) --> [].
tube_literals([tube(U, _, _, _)|Tubes]) --> [tube(U)], tube_literals(Tubes).

area_literals([]) --> [].
area_literals([area(Kind, Id, _)|Areas]) --> { Literal =.. [Kind, Id] }, [Literal], area_literals(Areas).

%   The cube's situation: each of the task's situation literals about it whose meaning holds on the boxes it
%   names (a tube's outer box, a wall's or a zone's).
cube_literals([], _, _, _) --> [].
cube_literals([cube(C, Box)|Cubes], Task, Tubes, Areas) -->
    { findall(L, situation_holds(Task, C-Box, Tubes, Areas, L), Situation) },
    [cube(C)|Situation],
    cube_literals(Cubes, Task, Tubes, Areas).

situation_holds(Task, Cube, Tubes, Areas, Literal) :-
    task_situation(Task, Literal, Cube, Boxes, Meaning),
    maplist(situation_box(Tubes, Areas), Boxes),
    tolerance(T),
    meaning(Meaning, slack(T, T), Constraints),
    satisfied(Constraints).

situation_box(Tubes, _, outer(Id, Box)) :- member(tube(Id, Box, _, _), Tubes).
situation_box(_, Areas, area(Kind, Id, Box)) :- member(area(Kind, Id, Box), Areas).

% tool_literals(Tools, Cubes, Tubes, Grip): what each tool and its parts are, how it is made, where it is.
tool_literals([], _, _, _) --> [].
tool_literals([tool(T, _, Parts)|Tools], Cubes, Tubes, Grip) -->
    { Parts = [part(G1, grasp(1), Handle, _, HandleSize), part(G2, grasp(2), _, _, _)|Hooks],
      in_grasp(2, Handle, Handle2) },
    [tool(T)],
    (   { meets(graspable(HandleSize, Grip)) } -> [graspable(T)] ; [] ),
    part_literals(Parts, T),
    attachment_literals(Hooks, 1, G1, Handle),
    attachment_literals(Hooks, 2, G2, Handle2),
    fits_across_literals(Hooks, HandleSize, Tubes),
    size_literals(Parts, Parts, Tubes),
    placement_literals(Parts, Cubes, Tubes),
    away_from(Cubes, T, Parts),
    tool_literals(Tools, Cubes, Tubes, Grip).

part_literals([], _) --> [].
part_literals([part(P, Role, _, _, _)|Parts], T) -->
    [part_of(P, T)],
    (   { Role == hook } -> [hook(T, P)] ; [handle(T, P)] ),
    part_literals(Parts, T).

%   attached_end and attached_side: each hook against the handle of one grasp, in that grasp's frame
%   (Handle is the handle's box there).
attachment_literals([], _, _, _) --> [].
attachment_literals([part(K, hook, Own, _, _)|Hooks], Grasp, G, Handle) -->
    { in_grasp(Grasp, Own, Hook) },
    (   { meets(attached_end(Handle, Hook, End)) } -> [attached_end(G, K, End)] ; [] ),
    (   { meets(attached_side(Handle, Hook, Side)) } -> [attached_side(G, K, Side)] ; [] ),
    attachment_literals(Hooks, Grasp, G, Handle).

%   fits_across: each hook beside its handle, whatever the grasp.
fits_across_literals([], _, _) --> [].
fits_across_literals([part(K, hook, _, _, HookSize)|Hooks], HandleSize, Tubes) -->
    fits_across(Tubes, K, HookSize, HandleSize),
    fits_across_literals(Hooks, HandleSize, Tubes).

fits_across([], _, _, _) --> [].
fits_across([tube(U, _, _, FreeSize)|Tubes], K, HookSize, HandleSize) -->
    (   { meets(fits_across(HookSize, HandleSize, FreeSize)) } -> [fits_across(K, U)] ; [] ),
    fits_across(Tubes, K, HookSize, HandleSize).

%   narrower, wider, longer, shorter: two parts of one tool, or a part and a tube's free space.
size_literals([], _, _) --> [].
size_literals([part(A, _, _, _, SizeA)|Parts], All, Tubes) -->
    compared_parts(All, A, SizeA),
    compared_tubes(Tubes, A, SizeA),
    size_literals(Parts, All, Tubes).

compared_parts([], _, _) --> [].
compared_parts([part(B, _, _, _, SizeB)|Parts], A, SizeA) -->
    (   { A == B } -> [] ; compared(A, B, SizeA, SizeB) ),
    compared_parts(Parts, A, SizeA).

compared_tubes([], _, _) --> [].
compared_tubes([tube(U, _, _, SizeU)|Tubes], A, SizeA) -->
    compared(A, U, SizeA, SizeU),
    compared_tubes(Tubes, A, SizeA).

compared(A, B, size(LA, WA), size(LB, WB)) -->
    (   { meets(narrower(size(LA, WA), size(LB, WB))) } -> [narrower(A, B)]
    ;   { meets(wider(size(LA, WA), size(LB, WB))) } -> [wider(A, B)]
    ;   []
    ),
    (   { meets(longer(size(LA, WA), size(LB, WB))) } -> [longer(A, B)]
    ;   { meets(shorter(size(LA, WA), size(LB, WB))) } -> [shorter(A, B)]
    ;   []
    ).

%   touching and in_free_space: each part, in U, against each cube and each tube.
placement_literals([], _, _) --> [].
placement_literals([part(P, _, _, Box, _)|Parts], Cubes, Tubes) -->
    touching(Cubes, P, Box),
    in_free_space(Tubes, P, Box),
    placement_literals(Parts, Cubes, Tubes).

% A part touches one face of a cube at most: boxes wider together than twice the tolerance cannot meet on
% two. (The boxes are taken apart in the head, so that the compiled cases share their fields.)
touching([], _, _) --> [].
touching([cube(C, box(CX0, CY0, CX1, CY1))|Cubes], P, box(PX0, PY0, PX1, PY1)) -->
    (   { meets(touching(box(PX0, PY0, PX1, PY1), box(CX0, CY0, CX1, CY1), Face)) }
    ->  [touching(P, C, Face)]
    ;   []
    ),
    touching(Cubes, P, box(PX0, PY0, PX1, PY1)).

in_free_space([], _, _) --> [].
in_free_space([tube(U, _, Free, _)|Tubes], P, Box) -->
    (   { meets(in_free_space(Box, Free)) } -> [in_free_space(P, U)] ; [] ),
    in_free_space(Tubes, P, Box).

%   away_from(Tool, Cube): every part of the tool apart from the cube.
away_from([], _, _) --> [].
away_from([cube(C, CubeBox)|Cubes], T, Parts) -->
    (   { all_apart(Parts, CubeBox) } -> [away_from(T, C)] ; [] ),
    away_from(Cubes, T, Parts).

all_apart([], _).
all_apart([part(_, _, _, Box, _)|Parts], CubeBox) :-
    meets(apart(Box, CubeBox)),
    all_apart(Parts, CubeBox).


/* ---------------------------------------------------------------------------------------------
   One literal
   --------------------------------------------------------------------------------------------- */

%!  holds(+Task, +World, ?Literal) is nondet.
%   Literal of Task holds in World. Raises an error if Literal is not a world literal or names an object
%   the world does not know, rather than quietly failing.
holds(Task, World, Literal) :-
    must_be(callable, Literal),
    (   world_literal(Literal)
    ->  true
    ;   domain_error(world_literal, Literal)
    ),
    world_view(Task, World, _, View),
    forall(object_argument(Literal, Id), must_be_known_object(View, Id)),
    view_state(View, State),
    member(Literal, State).

% object_argument(Literal, Id): Id, an argument of Literal, must name an object (it is not a value
% such as back or left).
object_argument(Literal, Id) :-
    Literal =.. [_|Args],
    member(Id, Args),
    atom(Id),
    \+ qualitative_value(Id).

must_be_known_object(View, Id) :-
    (   known_object(View, Id)
    ->  true
    ;   existence_error(object, Id)
    ).
