/*  design.pl -- the robot designs the tool it needs: from the learned tool_pose clause to
    the least material tool that satisfies it, solved with library(clpr).

    THE PROBLEM
    The tool is parametric: a handle HandleLength long (along x) and HandleWidth wide (across, y), and
    one hook, the head's Hook, on side Side, its centre At from the handle's back end, Length sticking
    out sideways from the handle's edge and Width along the handle; every part Thickness tall. The
    design places the tool in the tube's frame: the mouth at x = 0, the axis at y = 0, back = +x,
    left = +y (docs/conventions.md). The literals mean what geometry.pl says they mean, every "clearly"
    comparison kept by the perception tolerance T (world:tolerance/1) plus the design's Margin, every
    "within the tolerance" by T - Margin, so that the printed tool, perceived, keeps them.

    The constraints, posted in this order (the names are those a conflict reports):
      least_width(handle), least_width(hook)  every part at least MinWidth across (printable, held);
      hook_on_handle      the hook lies along the handle, at most half as wide as the handle is long
                          (the tool format's rule);
      gripper_holds(handle)  HandleWidth =< MaxOpening - FingerMargin;
      between_walls       handle and hook at least Clearance from either wall;
      beside_cube         the handle on the cube's open side, Clearance from it (solver.pl's beside);
      hook_behind_cube    the hook's front face at or behind the cube's back face;
      hook_spans_cube     the hook covers the cube's back face, from its open edge to Clearance from
                          the wall it lies against, so the pull does not turn it;
      before_back_wall    the handle's back end Clearance in front of the back wall;
      grip_outside_tube   the handle's front Outside metres in front of the mouth, where the gripper
                          holds it (the reach: long enough for the hook to get behind the cube);
      learned(L)          each literal L of h_g, in h_g's order;
      assumed(L)          each literal L of h_s that h_g lacks: learning never tested it, so it is
                          imposed, conservatively, and reported as an assumption of the design;
      chosen(L)           attached_end/attached_side, when the clause has none: the design's choice.
    Structural literals (attached_end, attached_side, narrower, wider, longer, shorter, fits_across)
    shape the tool. Placement literals (touching, in_free_space) do not: they constrain the tool's
    place, so a design is found only if some placement satisfies them with everything above. Scene
    literals (in_tube, in_tube_side, in_tube_depth, out_of_tube) are evaluated on the configuration
    first; they bind Side and Depth. A value the configuration leaves unbound (an end, a side, a face)
    is tried over its values (prolog/vocabulary.pl's ends, sides with the cube's first, and faces) and
    the least material wins, the earlier on a tie; if no choice works, the first choice's conflict is
    reported. check_tool/5 posts the given tool first, as given(tool).

    THE OBJECTIVE. The volume Thickness * (HandleLength * HandleWidth + Length * Width) is bilinear.
    The widths go first, each at its least value (HandleWidth, then Width); the volume is then linear
    and clpr minimises it; the hook then goes as far back as it may (At least), and the placement to
    the middle of the room left. Why that is the minimum is checked, not assumed: the result says
    `least` when each of the four dimensions equals its own infimum over all feasible designs (found
    by clpr's inf/2 beforehand); the volume grows with every dimension, so then no feasible design uses
    less material. It is so whenever narrower parts never need longer ones, as with every constraint
    above (a narrower hook only shortens the handle's reach). Otherwise the result says `widths_first`:
    the least material among the designs with the narrowest parts. Dimensions are rounded to
    micrometres, far inside every margin.

    CONFLICTS. When the constraints cannot hold together, they are posted in the order above until one
    fails; of that prefix, each constraint in turn is left out if the rest still conflict. What remains
    is a conflict no constraint can leave: no_design(conflict(Names)).

    INTERFACE (for `tooluse design`)
      Hypothesis  version_space(clause(tool_pose(Handle, Hook, Cube, Tube), Hs, Types), G, _, _), as
                  learner:read_hypothesis_file/2 returns it (G a list of h_g clauses' bodies sharing
                  h_s's variables; the design satisfies all of them);
      Scene       scene(InnerLength, InnerWidth, CubeSize, CubeSide, CubeDepth): the tube's free space
                  as perception measured it, the cube's edge, the wall it lies against (left or
                  right) and its front face's distance behind the mouth; metres;
      Limits      limits(MaxOpening, FingerMargin, Outside, Thickness, MinWidth, Clearance, Margin):
                  the gripper's widest opening, the width it gives up to its fingertips and their
                  clearance, the handle length the grasp needs in front of the mouth (the gripper
                  takes the handle a fixed offset from its front end, its fingers outside the tube),
                  the tool's thickness, the narrowest printable part, the gap kept to walls and cube,
                  and the design's margin over the perception tolerance (below it); metres.
    design_tool(+Hypothesis, +Scene, +Limits, -Result): Result is
      design(tool(HandleLength, HandleWidth, Thickness, [hook(Side, At, Length, Width)]),
             Assumptions, placement(X, Y), Minimality)
          Assumptions the assumed literals, objects named handle, hook, cube, tube; placement(X, Y) a
          place of the handle's centre in the tube's frame where every constraint holds; Minimality
          least or widths_first;
      no_design(configuration_fails(Named))  Named, learned(L) or assumed(L), is a scene literal
          this configuration does not satisfy: the clause says nothing for it;
      no_design(conflict(Names))  the named constraints cannot hold together.
    design_from_file(+File, +Scene, +Limits, -Result) reads the hypothesis file first.
    check_tool(+Hypothesis, +Scene, +Limits, +Tool, -Result) checks a given tool, the same Tool term:
      Result is fits(placement(X, Y)) or no_design(Why).
    tool_constraints(+Hypothesis, +Scene, +Limits, +Tool, -Names) names the constraints of the problem
      for a given tool, in the order above (the report of a design lists them).
    Malformed input raises an error naming the field and its value (Field = Value).

    Example (the default tube and cube, the clause of the paper's section 3):
      ?- design_tool(version_space(clause(tool_pose(H, K, C, T),
             [attached_end(H, K, back), in_tube_side(C, T, S), attached_side(H, K, S),
              touching(K, C, back)], []), [in_tube_side(C, T, S), attached_side(H, K, S)], [], []),
             scene(0.25, 0.12, 0.05, right, 0.08),
             limits(0.041666, 0.008, 0.12, 0.015, 0.01, 0.003, 0.002), R).
      R = design(tool(0.26, 0.01, 0.015, [hook(right, 0.005, 0.05, 0.01)]),
                 [attached_end(handle, hook, back), touching(hook, cube, back)],
                 placement(0.01, -0.002), least).
*/
:- module(design, [
    design_tool/4,
    design_from_file/4,
    check_tool/5,
    tool_constraints/5
]).

:- use_module(library(aggregate)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(yall)).
:- use_module(library(clpr)).
:- use_module(world, [tolerance/1]).
:- use_module(geometry, [meaning/3, linear_relations/2, satisfied/1]).
:- use_module(vocabulary, [literal_kind/2, value_kind/2, cube_face/1]).
:- use_module(learner, [read_hypothesis_file/2]).
:- use_module(version_space, [hg_union/3]).

%!  design_tool(+Hypothesis, +Scene, +Limits, -Result) is det.
%   The least material tool for the learned clause in this configuration (see the module comment).
design_tool(Hypothesis, Scene, Limits, Result) :-
    solve(Hypothesis, Scene, Limits, _, Result).

%!  check_tool(+Hypothesis, +Scene, +Limits, +Tool, -Result) is det.
%   Whether Tool meets every constraint of the design: fits(placement(X, Y)) or no_design(Why).
check_tool(Hypothesis, Scene, Limits, Tool, Result) :-
    must_be_tool(Tool),
    solve(Hypothesis, Scene, Limits, Tool, Result).

%!  tool_constraints(+Hypothesis, +Scene, +Limits, +Tool, -Names) is semidet.
%   Names are the names of the constraints of the design problem for Tool, in the order of the module
%   comment (given(tool) left out), with the values the configuration gives them and the design's
%   choices of end and side: those under which Tool meets every constraint, else the first with
%   Tool's side (check_tool/5 then names a conflict). Fails when the configuration fails the clause
%   or Tool's side is not one the clause allows there.
tool_constraints(Hypothesis, Scene, Limits, Tool, Names) :-
    must_be_tool(Tool),
    Tool = tool(_, _, _, [hook(Side, _, _, _)]),
    named_literals(Hypothesis, Scene, Named),
    scene_values(Named, Scene, none),
    shaping(Named, Shaping),
    Labelled = ( maplist(label_value(Scene), Shaping),
                 once(( member(N, Shaping), named_literal(N, attached_side(handle, hook, S)) )),
                 S == Side,
                 constraints(Shaping, Scene, Limits, Tool, _, Definitions, Constraints) ),
    (   once(( Labelled, feasible(Definitions, Constraints) ))
    ->  true
    ;   once(Labelled)
    ),
    findall(Name, ( member(c(Name, _), Constraints), Name \== given(tool) ), Names).

%!  design_from_file(+File, +Scene, +Limits, -Result) is det.
%   design_tool/4 for the hypothesis file learner:write_hypothesis_file/3 wrote.
design_from_file(File, Scene, Limits, Result) :-
    read_hypothesis_file(File, Hypothesis),
    design_tool(Hypothesis, Scene, Limits, Result).

% solve(Hypothesis, Scene, Limits, Tool, Result): designs a tool (Tool unbound) or checks Tool.
solve(Hypothesis, Scene, Limits, Tool, Result) :-
    check_fields(limits, Limits),
    named_literals(Hypothesis, Scene, Named),
    scene_values(Named, Scene, Failed),
    (   Failed \== none
    ->  Result = no_design(configuration_fails(Failed))
    ;   shaping(Named, Shaping),
        findall(Outcome, outcome(Shaping, Scene, Limits, Tool, Outcome), Outcomes),
        best(Outcomes, Result)
    ).

% named_literals(Hypothesis, Scene, Named): the literals of every clause of G as learned(L) (a tool that
% satisfies them all satisfies each clause the examples left open), then h_s's others as assumed(L), over
% the objects handle, hook, cube and tube.
named_literals(version_space(Hs0, G, _, _), Scene, Named) :-
    check_fields(scene, Scene),
    Hs0 = clause(Head, HsBody, _),
    hg_union(Hs0, G, HgBody),
    copy_term(Head-HsBody-HgBody, tool_pose(handle, hook, cube, tube)-Hs-Hg),
    maplist(must_be_design_literal(Scene), Hg),
    maplist(must_be_design_literal(Scene), Hs),
    exclude(identical_member(Hg), Hs, Untested),
    maplist(tagged(learned), Hg, Learned),
    maplist(tagged(assumed), Untested, Assumed),
    append(Learned, Assumed, Named).

% shaping(Named, Shaping): the literals that shape the tool or its place, with the design's choices.
shaping(Named, Shaping) :-
    exclude(scene_named, Named, Shaping0),
    with_choices(Shaping0, Shaping).

identical_member(List, X) :- member(Y, List), Y == X, !.

tagged(Tag, Literal, Named) :- Named =.. [Tag, Literal].

named_literal(Named, Literal) :- arg(1, Named, Literal).

scene_named(Named) :- named_literal(Named, Literal), scene_literal(Literal).

% scene_values(Named, Scene, Failed): the scene literals, in order, hold in the configuration and
% bind their values (the cube's side, its depth), up to Failed, the first that does not; or none.
scene_values([], _, none).
scene_values([Named|More], Scene, Failed) :-
    named_literal(Named, Literal),
    (   ( \+ scene_literal(Literal) ; scene_holds(Literal, Scene) )
    ->  scene_values(More, Scene, Failed)
    ;   Failed = Named
    ).

% with_choices(Named0, Named): the hook's end and side are the design's choice where no literal says.
with_choices(Named0, Named) :-
    findall(chosen(Choice),
            ( member(Choice, [attached_end(handle, hook, _), attached_side(handle, hook, _)]),
              \+ ( member(N, Named0), named_literal(N, Choice) ) ),
            Choices),
    append(Named0, Choices, Named).

% outcome(Named, Scene, Limits, Tool, Outcome): one outcome per choice of the values left free:
% found(Volume, Result) or conflict(Names).
outcome(Named, Scene, Limits, Tool, Outcome) :-
    maplist(label_value(Scene), Named),
    constraints(Named, Scene, Limits, Tool, Vars, Definitions, Constraints),
    (   feasible(Definitions, Constraints)
    ->  found(Tool, Named, Limits, Vars, Definitions, Constraints, Outcome)
    ;   small_conflict(Definitions, Constraints, Names),
        Outcome = conflict(Names)
    ).

% best(Outcomes, Result): the least volume, the first of equals; with none, the first conflict.
best(Outcomes, Result) :-
    findall(Volume-Found, member(found(Volume, Found), Outcomes), Pairs),
    (   keysort(Pairs, [_-Result|_])
    ->  true
    ;   Outcomes = [conflict(Names)|_],
        Result = no_design(conflict(Names))
    ).


/* ---------------------------------------------------------------------------------------------
   The literals
   --------------------------------------------------------------------------------------------- */

scene_literal(Literal) :- literal_kind(Literal, situation).

% design_literal(Template): the literals of a tool_pose clause this module understands.
design_literal(Literal) :- scene_literal(Literal).
design_literal(attached_end(_, _, _)).
design_literal(attached_side(_, _, _)).
design_literal(narrower(_, _)).
design_literal(wider(_, _)).
design_literal(longer(_, _)).
design_literal(shorter(_, _)).
design_literal(fits_across(_, _)).
design_literal(touching(_, _, _)).
design_literal(in_free_space(_, _)).

% value_domain(Literal, Scene, Value, Values): Literal's attribute argument Value ranges over Values,
% in the order the design tries them.
value_domain(attached_end(_, _, V), _, V, Ends) :- findall(E, value_kind(E, end), Ends).
value_domain(attached_side(_, _, V), scene(_, _, _, Side, _), V, [Side, Other]) :- other_side(Side, Other).
value_domain(in_tube_side(_, _, V), _, V, Sides) :- findall(S, value_kind(S, side), Sides).
value_domain(in_tube_depth(_, _, V), _, V, Depths) :- findall(D, value_kind(D, depth), Depths).
value_domain(touching(_, _, V), _, V, Faces) :- findall(F, cube_face(F), Faces).

other_side(Side, Other) :- value_kind(Other, side), Other \== Side.

% must_be_design_literal(Scene, Literal): every argument of Literal names one of the head's objects,
% but its attribute value, unbound or one of its values; otherwise a domain error names it.
must_be_design_literal(Scene, Literal) :-
    (   callable(Literal), design_literal(Literal),
        forall(( arg(_, Literal, A), \+ ( value_domain(Literal, Scene, V, _), V == A ) ),
               ( atom(A), memberchk(A, [handle, hook, cube, tube]) )),
        (   value_domain(Literal, Scene, V, Values)
        ->  ( var(V) ; memberchk(V, Values) )
        ;   true
        )
    ->  true
    ;   domain_error(tool_pose_literal, Literal)
    ).

label_value(Scene, Named) :-
    named_literal(Named, Literal),
    (   value_domain(Literal, Scene, V, Values), var(V)
    ->  member(V, Values)
    ;   true
    ).

% scene_holds(Literal, Scene): Literal holds in the configuration as world.pl judges it, on the cube's
% box and the free space's (world.pl takes the tube's outer box: the depth is judged here against the
% middle of the free space, half a wall shallower), binding its value.
scene_holds(Literal, Scene) :-
    Literal =.. [Name, cube, tube|Values],
    of(box_of, _, Scene, [cube-Cube, tube-Tube]),
    Meaning =.. [Name, Cube, Tube|Values],
    tolerance(T),
    meaning(Meaning, slack(T, T), Constraints),
    satisfied(Constraints).


/* ---------------------------------------------------------------------------------------------
   The constraints
   --------------------------------------------------------------------------------------------- */

%   The unknowns, v(L, W, K, V, P, Q, Xb, Yc, KY0, KY1): the handle's length L and width W; the
%   hook's length K and width V; P and Q, how far the hook's front and back faces lie in front of the
%   handle's back end (V = P - Q, At = (P + Q) / 2); in the tube's frame, the handle's back end Xb
%   and centre line Yc, and the hook's sides KY0 and KY1 (K = KY1 - KY0).

% constraints(Named, Scene, Limits, Tool, Vars, Definitions, Constraints): Constraints, c(Name, List)
% in the order of the module comment, each List of clpr constraints; Definitions always hold. A
% given Tool comes first, as given(tool).
constraints(Named, Scene, Limits, Tool, Vars, [V = P - Q, K = KY1 - KY0], Constraints) :-
    Vars = v(_, _, K, V, P, Q, _, _, KY0, KY1),
    tolerance(T),
    arg(7, Limits, Margin),
    Clearly is T + Margin,
    Within is T - Margin,
    Model = model(Vars, Scene, Limits, slack(Clearly, Within)),
    (   var(Tool) -> Given = [] ; given_tool(Tool, Vars, Given) ),
    physical(Model, Physical),
    maplist(literal_constraint(Model), Named, FromLiterals),
    append([Given, Physical, FromLiterals], Constraints).

given_tool(tool(L, W, _, [hook(Side, At, K, V)]), Vars,
           [c(given(tool), [Length = L, Width = W, HookLength = K, HookWidth = V, Q = At - V / 2 | Form])]) :-
    Vars = v(Length, Width, HookLength, HookWidth, _, Q, _, _, _, _),
    side_form(Side, Vars, Form).

% side_form(Side, Vars, Form): the hook's root is the handle's edge on Side.
side_form(left, v(_, W, _, _, _, _, _, Yc, KY0, _), [KY0 = Yc + W / 2]).
side_form(right, v(_, W, _, _, _, _, _, Yc, _, KY1), [KY1 = Yc - W / 2]).

% physical(Model, Constraints): the tool's and the scene's limits; the walls and the cube with
% geometry.pl's meanings at Clearance from them.
physical(model(Vars, Scene, Limits, _), [
    c(least_width(handle), [W >= MinWidth]),
    c(least_width(hook), [V >= MinWidth, K >= MinWidth]),
    c(hook_on_handle, [Q >= 0, P =< L, V =< L / 2]),
    c(gripper_holds(handle), Holds),
    c(between_walls, Walls),
    c(beside_cube, Beside),
    c(hook_behind_cube, [KX0 >= CX1]),
    c(hook_spans_cube, Spans),
    c(before_back_wall, BeforeBackWall),
    c(grip_outside_tube, [Xb - L =< -Outside])
]) :-
    Scene = scene(_, _, _, Side, _),
    Vars = v(L, W, K, V, P, Q, Xb, _, KY0, KY1),
    Limits = limits(Opening, FingerMargin, Outside, _, MinWidth, Clearance, _),
    of(box_of, Vars, Scene, [handle-Handle, hook-Hook, tube-Tube, cube-Cube]),
    Hook = box(KX0, _, _, _),
    Cube = box(_, CY0, CX1, CY1),
    Room = slack(Clearance, -Clearance),
    relations([graspable(size(L, W), Opening)], slack(FingerMargin, 0), Holds),
    relations([between_walls(Handle, Tube), between_walls(Hook, Tube)], Room, Walls),
    relations([beside(Handle, Cube, Side)], Room, Beside),
    relations([before_back_wall(Handle, Tube)], Room, BeforeBackWall),
    spans(Side, KY0, KY1, CY0, CY1, Clearance, Spans).

% spans(CubeSide, KY0, KY1, CY0, CY1, Clearance, Constraints): the hook across the cube's back face
% from its open edge to Clearance from the wall.
spans(left, KY0, KY1, CY0, CY1, C, [KY0 =< CY0, KY1 >= CY1 - C]).
spans(right, KY0, KY1, CY0, CY1, C, [KY0 =< CY0 + C, KY1 >= CY1]).

% box_of(Thing, Vars, Scene, Box): a part's box in the tube's frame, the cube's, the free space's.
box_of(handle, v(L, W, _, _, _, _, Xb, Yc, _, _), _, box(Xb - L, Yc - W / 2, Xb, Yc + W / 2)).
box_of(hook, v(_, _, _, _, P, Q, Xb, _, KY0, KY1), _, box(Xb - P, KY0, Xb - Q, KY1)).
box_of(cube, _, Scene, Box) :- cube_box(Scene, Box).
box_of(tube, _, scene(TL, TW, _, _, _), box(0, Low, TL, High)) :- High is TW / 2, Low is -High.

cube_box(scene(_, TW, S, left, D), box(D, Y0, X1, Y1)) :- Y1 is TW / 2, Y0 is Y1 - S, X1 is D + S.
cube_box(scene(_, TW, S, right, D), box(D, Y0, X1, Y1)) :- Y0 is -TW / 2, Y1 is Y0 + S, X1 is D + S.

% size_of(Thing, Vars, Scene, Size): the size geometry:part_size/3 gives the part's box (the unknowns
% themselves) or the free space's.
size_of(handle, v(L, W, _, _, _, _, _, _, _, _), _, size(L, W)).
size_of(hook, v(_, _, K, V, _, _, _, _, _, _), _, size(K, V)).
size_of(tube, _, scene(TL, TW, _, _, _), size(TL, TW)).

part(handle).
part(hook).

% compared(A, B): world.pl sizes A against B: two parts, or a part and the tube.
compared(A, B) :- part(A), ( part(B) ; B == tube ), A \== B.

literal_constraint(Model, Named, c(Named, Constraints)) :-
    named_literal(Named, Literal),
    (   meaning_of(Literal, Model, Constraints0) -> Constraints = Constraints0 ; Constraints = [0 >= 1] ).

% meaning_of(Literal, Model, Constraints): Literal holds, with the margin, when Constraints do:
% geometry.pl's meaning on the design's boxes and sizes, and for a hook's side the tool format's rule
% that its root is the handle's edge. It fails for a literal that holds of no tool (narrower(cube,
% tube)): that one cannot be met.
meaning_of(Literal, model(Vars, Scene, _, Slack), Constraints) :-
    in_place(Literal, Vars, Scene, Meaning),
    relations([Meaning], Slack, Relations),
    (   Literal = attached_side(_, _, Side)
    ->  side_form(Side, Vars, Form),
        append(Form, Relations, Constraints)
    ;   Constraints = Relations
    ).

% in_place(Literal, Vars, Scene, Meaning): Literal with the design's boxes or sizes in place of its
% objects, for geometry:meaning/3.
in_place(attached_end(handle, hook, End), V, S, attached_end(H, K, End)) :-
    of(box_of, V, S, [handle-H, hook-K]).
in_place(attached_side(handle, hook, Side), V, S, attached_side(H, K, Side)) :-
    of(box_of, V, S, [handle-H, hook-K]).
in_place(touching(P, cube, Face), V, S, touching(Box, C, Face)) :- part(P), of(box_of, V, S, [P-Box, cube-C]).
in_place(in_free_space(P, tube), V, S, in_free_space(Box, U)) :- part(P), of(box_of, V, S, [P-Box, tube-U]).
in_place(fits_across(hook, tube), V, S, fits_across(K, H, U)) :-
    of(size_of, V, S, [hook-K, handle-H, tube-U]).
in_place(Literal, V, S, Meaning) :-
    Literal =.. [Comparison, A, B],
    memberchk(Comparison, [narrower, wider, longer, shorter]),
    compared(A, B),
    of(size_of, V, S, [A-SizeA, B-SizeB]),
    Meaning =.. [Comparison, SizeA, SizeB].

% of(Of, Vars, Scene, Pairs): each Thing-Value of Pairs is call(Of, Thing, Vars, Scene, Value).
of(_, _, _, []).
of(Of, Vars, Scene, [Thing-Value|Pairs]) :-
    call(Of, Thing, Vars, Scene, Value),
    of(Of, Vars, Scene, Pairs).

% relations(Meanings, Slack, Relations): geometry.pl's meanings, with Slack, as clpr relations.
relations([], _, []).
relations([Meaning|Meanings], Slack, Relations) :-
    meaning(Meaning, Slack, Constraints),
    linear_relations(Constraints, These),
    append(These, More, Relations),
    relations(Meanings, Slack, More).


/* ---------------------------------------------------------------------------------------------
   Solving
   --------------------------------------------------------------------------------------------- */

post(Definitions, Constraints) :-
    maplist(post_one, Definitions),
    forall_posted(Constraints).

forall_posted([]).
forall_posted([c(_, List)|More]) :-
    maplist(post_one, List),
    forall_posted(More).

post_one(Constraint) :- {Constraint}.

% feasible(Definitions, Constraints): they hold together; nothing stays posted.
feasible(Definitions, Constraints) :-
    \+ \+ post(Definitions, Constraints).

% small_conflict(Definitions, Constraints, Names): the shortest prefix of Constraints that cannot
% hold, less each constraint, in order, without which the rest still cannot (module comment).
small_conflict(Definitions, Constraints, Names) :-
    append(Prefix, _, Constraints),
    \+ feasible(Definitions, Prefix),
    !,
    foldl(leave_out_if_still_conflicting(Definitions), Prefix, Prefix, Conflict),
    maplist(arg(1), Conflict, Names).

leave_out_if_still_conflicting(Definitions, C, Kept0, Kept) :-
    exclude(==(C), Kept0, Rest),
    (   feasible(Definitions, Rest) -> Kept = Kept0 ; Kept = Rest ).

% found(Tool, Named, Limits, Vars, Definitions, Constraints, Outcome): a given tool fits; an unbound
% one is designed (the objective of the module comment).
found(Tool, _, _, Vars, Definitions, Constraints, found(0, fits(Placement))) :-
    nonvar(Tool),
    !,
    post(Definitions, Constraints),
    placement(Vars, Placement).
found(Tool, Named, Limits, Vars, Definitions, Constraints, found(Volume, Design)) :-
    Design = design(Tool, Assumptions, Placement, Minimality),
    Tool = tool(L, W, Thickness, [hook(Side, At, K, V)]),
    Vars = v(L0, W0, K0, V0, P0, Q0, _, _, _, _),
    infima(Definitions, Constraints, Vars, Infima),
    post(Definitions, Constraints),
    at_least(W0), at_least(V0),
    minimize(W0 * L0 + V0 * K0),
    at_least(L0), at_least(K0), at_least(Q0),
    placement(Vars, Placement),
    maplist(micrometres, [L0, W0, K0, V0, (P0 + Q0) / 2], [L, W, K, V, At]),
    arg(4, Limits, Thickness),
    Volume is Thickness * (L * W + K * V),
    (   maplist([D, I]>>(D =< I + 1.0e-6), [L, W, K, V], Infima)
    ->  Minimality = least
    ;   Minimality = widths_first
    ),
    once(( member(N, Named), named_literal(N, attached_side(handle, hook, Side)) )),
    findall(A, member(assumed(A), Named), Assumptions).

% infima(Definitions, Constraints, Vars, Infima): the least L, W, K and V each on its own over every
% design that meets the constraints; none if one is unbounded.
infima(Definitions, Constraints, Vars, Infima) :-
    (   findall(Infima0, ( copy_term(Definitions-Constraints-Vars, D-C-v(L, W, K, V, _, _, _, _, _, _)),
                           post(D, C),
                           maplist(inf, [L, W, K, V], Infima0) ),
                [Infima1])
    ->  Infima = Infima1
    ;   Infima = none
    ).

% placement(Vars, placement(X, Y)): the handle's centre, the tool set in the middle of its room.
placement(v(L, _, _, _, _, _, Xb, Yc, _, _), placement(X, Y)) :-
    middle(Xb), middle(Yc),
    micrometres(Xb - L / 2, X),
    micrometres(Yc, Y).

at_least(X) :- ( number(X) -> true ; inf(X, I), {X = I} ).

middle(X) :-
    (   number(X) -> true
    ;   inf(X, Low), sup(X, High) -> {X = (Low + High) / 2}
    ;   inf(X, Low) -> {X = Low}
    ;   sup(X, High) -> {X = High}
    ;   {X = 0}
    ).

% micrometres(Expression, Value): Value is Expression's, fixed by the constraints (clpr may hold it
% without binding its variables), to the micrometre, so the tool format reads well.
micrometres(Expression, Value) :-
    {X = Expression},
    (   number(X) -> Exact = X ; inf(X, Exact) ),
    Value is round(Exact * 1.0e6) / 1.0e6.


/* ---------------------------------------------------------------------------------------------
   Checking the input
   --------------------------------------------------------------------------------------------- */

% field(Kind, Position, Name, Check): the fields of scene/5 and limits/7.
field(scene, 1, inner_length, positive).
field(scene, 2, inner_width, positive).
field(scene, 3, cube_size, positive).
field(scene, 4, cube_side, side).
field(scene, 5, cube_depth, non_negative).
field(limits, 1, max_opening, positive).
field(limits, 2, finger_margin, non_negative).
field(limits, 3, outside, non_negative).
field(limits, 4, thickness, positive).
field(limits, 5, min_width, positive).
field(limits, 6, clearance, non_negative).
field(limits, 7, margin, below_tolerance).

valid(positive, X) :- number(X), X > 0.
valid(non_negative, X) :- number(X), X >= 0.
valid(side, X) :- atom(X), other_side(X, _).
valid(below_tolerance, X) :- number(X), X >= 0, tolerance(T), X < T.

% check_fields(Kind, Term): Term is a well-formed scene or limits, or an error names the field.
check_fields(Kind, Term) :-
    aggregate_all(count, field(Kind, _, _, _), Arity),
    (   compound(Term), functor(Term, Kind, Arity) -> true ; type_error(Kind/Arity, Term) ),
    forall(field(Kind, I, Name, Check),
           ( arg(I, Term, X), ( valid(Check, X) -> true ; domain_error(Check, Name = X) ) )),
    consistent(Term).

% consistent(Term): the cube lies in the tube.
consistent(scene(Length, Width, Size, _, Depth)) :-
    !,
    (   Depth + Size =< Length -> true ; domain_error(inside_the_tube, cube_depth = Depth) ),
    (   Size < Width -> true ; domain_error(narrower_than_the_tube, cube_size = Size) ).
consistent(_).

% must_be_tool(Tool): a tool term with one hook, or an error names what is wrong.
must_be_tool(Tool) :-
    (   Tool = tool(L, W, Th, [hook(Side, At, K, V)]), valid(side, Side),
        forall(member(X, [L, W, Th, At, K, V]), valid(positive, X))
    ->  true
    ;   domain_error(tool_with_one_hook, Tool)
    ).
