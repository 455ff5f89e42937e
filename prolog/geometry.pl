/*  The numeric meaning of the literals, stated once.

    A literal about where things are or how big they are means a few linear comparisons between the fields
    of boxes box(X0, Y0, X1, Y1) (X0 < X1, Y0 < Y1) and sizes size(Length, Width). meaning/3 states them for
    the literal with boxes (or sizes) in place of its objects. A field may be a number or a CLP(R)
    expression, so the one statement has three readings:
      world.pl    checks the literals on perceived boxes, every field a number (numeric_goal/3, compiled
                  into its clauses, or satisfied/1);
      solver.pl   posts the placement literals and the action's constraints to library(clpr) (post/1), the
                  held tool's place (X, Y) free: its parts are box(X0 + X, Y0 + Y, X1 + X, Y1 + Y);
      design.pl   posts them with the tool's sizes free.
    The readings differ only in the slack, slack(Clearly, Within): a comparison that must hold clearly
    holds by more than Clearly, one that must hold within the tolerance may miss by up to Within.
      world.pl    slack(T, T), T the perception tolerance (world:tolerance/1): what perception cannot tell
                  apart counts as the same;
      solver.pl   slack(T, 0): contact and containment exact, so the pose, perceived, keeps the literal with
                  the tolerance to spare;
      design.pl   slack(T + M, T - M), M its margin: a designed tool perceived with an error below M / 2 in
                  every coordinate keeps each literal; its physical limits (the walls, the cube) take
                  slack(Clearance, -Clearance), at least Clearance from them.
    A larger Clearly or a smaller Within asks more, so what meets a literal with one slack meets it with
    any slack that asks less, and with world's a comparison and its negation (at_most(A, B) against
    clearly_less(B, A)) cover every case.

    The comparisons (Amount a number, the slack's part):
      clearly_less(A, B, Amount)  A < B - Amount;
      at_most(A, B, Amount)       A =< B + Amount (a negative Amount asks for room);
      about_equal(A, B, Amount)   |A - B| =< Amount;
      any(Comparisons)            one of them holds: not convex, so checked on numbers only.
    Posted to clpr, a strict comparison becomes its closure: the solver and the design take the bounds of
    what they post, and an open set does not attain them.
*/
:- module(geometry, [
    meaning/3,
    inside/3,
    centre_x/2,
    centre_y/2,
    side_of/5,
    part_size/3,
    satisfied/1,
    post/1,
    linear_relations/2,
    numeric_goal/3
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(clpr), [{}/1]).

:- multifile meaning/3.                 % each task module adds its situation literals' meanings

%!  meaning(?Literal, +Slack, -Constraints) is nondet.
%   Constraints, a list of comparisons that must all hold, are what Literal means with Slack, Literal being
%   a literal with boxes (in one frame) or sizes in place of its objects. A value the literal takes (a side,
%   an end, a face, a depth) may be left unbound: there is a solution for each value, in the vocabulary's
%   order. The literals every task shares (each task's situation literals are stated in its task module,
%   tube_task.pl and reach_task.pl, as clauses of this predicate):
%
%     attached_end(HandleBox, HookBox, End)         in the tool's frame: the hook's back face (+x) at
%                                                   the handle's back end (back); its front face at the
%                                                   front end and clearly not at the back (front);
%                                                   clearly at neither end (middle);
%     attached_side(HandleBox, HookBox, Side)       the hook's centre clearly left (+y) or right of the
%                                                   handle's;
%     narrower(SizeA, SizeB), wider(SizeA, SizeB)   A's width clearly less, or more, than B's;
%     longer(SizeA, SizeB), shorter(SizeA, SizeB)   A's length clearly more, or less;
%     fits_across(HookSize, HandleSize, FreeSize)   the hook's length and the handle's width together
%                                                   clearly less than the free space's width;
%     graspable(HandleSize, Gap)                    the handle's width clearly less than the gap between
%                                                   the open fingertips;
%     touching(PartBox, CubeBox, Face)              the part's side facing the cube's Face (back: +x, front,
%                                                   left: +y, right) about equal to it, the two boxes
%                                                   overlapping along it clearly;
%     in_free_space(PartBox, FreeBox)               the part within the side walls and its back end
%                                                   within the back wall, each within the slack, and
%                                                   clearly past the mouth;
%     apart(PartBox, CubeBox)                       the boxes clearly apart along x or along y;
%     away_from(PartBoxes, CubeBox)                 every part apart from the cube;
%     between_walls(Box, FreeBox)                   within the side walls (y);
%     before_back_wall(Box, FreeBox)                its back end within the back wall (x);
%     beside(HandleBox, CubeBox, CubeSide)          the handle across from the cube against the CubeSide
%                                                   wall: on its right if that is left, on its left if
%                                                   right.
%
%   Sizes are part_size/3's. Fails for a Literal that is none of these.
meaning(attached_end(box(_, _, HX1, _), box(_, _, KX1, _), back), slack(_, Within),
        [at_most(HX1, KX1, Within)]).
meaning(attached_end(box(HX0, _, HX1, _), box(KX0, _, KX1, _), front), slack(Clearly, Within),
        [at_most(KX0, HX0, Within), clearly_less(KX1, HX1, Clearly)]).
meaning(attached_end(box(HX0, _, HX1, _), box(KX0, _, KX1, _), middle), slack(Clearly, _),
        [clearly_less(KX1, HX1, Clearly), clearly_less(HX0, KX0, Clearly)]).
meaning(attached_side(Handle, Hook, Side), slack(Clearly, _), [Comparison]) :-
    centre_y(Handle, HY),
    centre_y(Hook, KY),
    side_of(Side, HY, KY, Clearly, Comparison).
meaning(narrower(size(_, WA), size(_, WB)), slack(Clearly, _), [clearly_less(WA, WB, Clearly)]).
meaning(wider(size(_, WA), size(_, WB)), slack(Clearly, _), [clearly_less(WB, WA, Clearly)]).
meaning(longer(size(LA, _), size(LB, _)), slack(Clearly, _), [clearly_less(LB, LA, Clearly)]).
meaning(shorter(size(LA, _), size(LB, _)), slack(Clearly, _), [clearly_less(LA, LB, Clearly)]).
meaning(fits_across(size(Length, _), size(_, HandleWidth), size(_, Width)), slack(Clearly, _),
        [clearly_less(Length + HandleWidth, Width, Clearly)]).
meaning(graspable(size(_, Width), Gap), slack(Clearly, _), [clearly_less(Width, Gap, Clearly)]).
meaning(touching(Part, Cube, Face), Slack, Constraints) :-
    touching(Face, Part, Cube, Slack, Constraints).
meaning(in_free_space(box(_, PY0, PX1, PY1), box(FX0, FY0, FX1, FY1)), slack(Clearly, Within),
        [at_most(FY0, PY0, Within), at_most(PY1, FY1, Within), clearly_less(FX0, PX1, Clearly),
         at_most(PX1, FX1, Within)]).
meaning(apart(box(AX0, AY0, AX1, AY1), box(BX0, BY0, BX1, BY1)), slack(Clearly, _),
        [any([clearly_less(AX1, BX0, Clearly), clearly_less(BX1, AX0, Clearly),
              clearly_less(AY1, BY0, Clearly), clearly_less(BY1, AY0, Clearly)])]).
meaning(away_from(Parts, Cube), Slack, Constraints) :-
    all_apart(Parts, Cube, Slack, Constraints).
meaning(between_walls(box(_, Y0, _, Y1), box(_, FY0, _, FY1)), slack(_, Within),
        [at_most(FY0, Y0, Within), at_most(Y1, FY1, Within)]).
meaning(before_back_wall(box(_, _, X1, _), box(_, _, FX1, _)), slack(_, Within), [at_most(X1, FX1, Within)]).
meaning(beside(box(_, _, _, HY1), box(_, CY0, _, _), left), slack(_, Within), [at_most(HY1, CY0, Within)]).
meaning(beside(box(_, HY0, _, _), box(_, _, _, CY1), right), slack(_, Within), [at_most(CY1, HY0, Within)]).

all_apart([], _, _, []).
all_apart([Part|Parts], Cube, Slack, Constraints) :-
    meaning(apart(Part, Cube), Slack, Apart),
    append(Apart, More, Constraints),
    all_apart(Parts, Cube, Slack, More).

%!  inside(?Box, ?Area, -Constraints) is det.
%   Box's centre within the box Area (no slack).
inside(Box, box(X0, Y0, X1, Y1),
       [at_most(X0, X, 0), at_most(X, X1, 0), at_most(Y0, Y, 0), at_most(Y, Y1, 0)]) :-
    centre_x(Box, X),
    centre_y(Box, Y).

%!  centre_x(?Box, -X) is det.
%!  centre_y(?Box, -Y) is det.
%   The expression of the box's centre along x (y).
centre_x(box(X0, _, X1, _), (X0 + X1) / 2).
centre_y(box(_, Y0, _, Y1), (Y0 + Y1) / 2).

%!  side_of(?Side, +Axis, +Y, +Clearly, -Comparison) is nondet.
%   Comparison says Y is clearly on Side (left: +y) of Axis.
side_of(left, Axis, Y, Clearly, clearly_less(Axis, Y, Clearly)).
side_of(right, Axis, Y, Clearly, clearly_less(Y, Axis, Clearly)).

% touching(Face, PartBox, CubeBox, Slack, Constraints): the part's facing side about equal to the cube's
% Face, their extents along it overlapping clearly.
touching(back, box(PX0, PY0, _, PY1), box(_, CY0, CX1, CY1), Slack, Constraints) :-
    contact(PX0, CX1, PY0, PY1, CY0, CY1, Slack, Constraints).
touching(front, box(_, PY0, PX1, PY1), box(CX0, CY0, _, CY1), Slack, Constraints) :-
    contact(PX1, CX0, PY0, PY1, CY0, CY1, Slack, Constraints).
touching(left, box(PX0, PY0, PX1, _), box(CX0, _, CX1, CY1), Slack, Constraints) :-
    contact(PY0, CY1, PX0, PX1, CX0, CX1, Slack, Constraints).
touching(right, box(PX0, _, PX1, PY1), box(CX0, CY0, CX1, _), Slack, Constraints) :-
    contact(PY1, CY0, PX0, PX1, CX0, CX1, Slack, Constraints).

% contact(P, C, A0, A1, B0, B1, Slack, Constraints): P about equal to C; the intervals [A0, A1] and
% [B0, B1] share more than Clearly: min(A1, B1) - max(A0, B0) > Clearly.
contact(P, C, A0, A1, B0, B1, slack(Clearly, Within),
        [about_equal(P, C, Within), clearly_less(A0, A1, Clearly), clearly_less(B0, A1, Clearly),
         clearly_less(A0, B1, Clearly), clearly_less(B0, B1, Clearly)]).

%!  part_size(+Role, +Box, -Size) is det.
%   Size is size(Length, Width), expressions of the fields of Box, the box of a part in its tool's frame
%   (Role handle or hook) or a tube's free space (Role tube). A handle's length runs along the tool's x, a
%   hook's sticks out across it (along y), a tube's runs along its axis; a width is the extent across.
part_size(handle, box(X0, Y0, X1, Y1), size(X1 - X0, Y1 - Y0)).
part_size(hook, box(X0, Y0, X1, Y1), size(Y1 - Y0, X1 - X0)).
part_size(tube, box(X0, Y0, X1, Y1), size(X1 - X0, Y1 - Y0)).


/* ---------------------------------------------------------------------------------------------
   The readings
   --------------------------------------------------------------------------------------------- */

%!  satisfied(+Constraints) is semidet.
%   Every comparison of Constraints holds, their fields numbers.
satisfied(Constraints) :-
    arithmetic(Constraints, Goal),
    call(Goal).

%!  numeric_goal(+Literal, +Slack, -Goal) is det.
%   Goal is the arithmetic that checks meaning(Literal, Slack, _) on numbers, for a module to compile into
%   its clauses (goal_expansion/2) where Literal's fields are still variables. With a value left unbound,
%   Goal is the disjunction of its solutions, each binding the value.
numeric_goal(Literal, Slack, Goal) :-
    term_variables(Literal, Variables),
    findall(Variables-Check, ( meaning(Literal, Slack, Constraints), arithmetic(Constraints, Check) ), Cases),
    (   Cases == []
    ->  domain_error(geometry_literal, Literal)
    ;   maplist(case_goal(Variables), Cases, Goals),
        disjunction(Goals, Goal)
    ).

% case_goal(Variables, Copy-Check, Goal): a solution's copy of Variables is joined to Variables where it
% stayed a variable of its own (at compile time) and unified with them where meaning/3 bound it (at run
% time).
case_goal(Variables, Copy-Check, Goal) :-
    foldl(join, Variables, Copy, []-Check, _-Goal).

join(Variable, Value, Joined-Goal0, [Value|Joined]-Goal) :-
    (   var(Value), \+ ( member(Other, Joined), Other == Value )
    ->  Variable = Value, Goal = Goal0
    ;   Goal = (Variable = Value, Goal0)
    ).

disjunction([Goal], Goal) :- !.
disjunction([Goal|Goals], (Goal ; Rest)) :- disjunction(Goals, Rest).

% arithmetic(Constraints, Goal): the conjunction of the comparisons as arithmetic.
arithmetic([], true).
arithmetic([Constraint], Goal) :- !, comparison_goal(Constraint, Goal).
arithmetic([Constraint|Constraints], (Goal, Goals)) :-
    comparison_goal(Constraint, Goal),
    arithmetic(Constraints, Goals).

comparison_goal(clearly_less(A, B, Amount), A < B - Amount).
comparison_goal(at_most(A, B, Amount), Goal) :-
    (   Amount == 0 -> Goal = (A =< B) ; Goal = (A =< B + Amount) ).
comparison_goal(about_equal(A, B, Amount), abs(A - B) =< Amount).
comparison_goal(any(Comparisons), Goal) :- alternatives(Comparisons, Goal).

alternatives([Comparison], Goal) :- !, comparison_goal(Comparison, Goal).
alternatives([Comparison|Comparisons], (Goal -> true ; Goals)) :-
    comparison_goal(Comparison, Goal),
    alternatives(Comparisons, Goals).

%!  post(+Constraints) is semidet.
%   Posts Constraints to library(clpr), as linear_relations/2 gives them; fails if they cannot hold with
%   what is posted already.
post(Constraints) :-
    linear_relations(Constraints, Relations),
    post_relations(Relations).

post_relations([]).
post_relations([Relation|Relations]) :-
    {Relation},
    post_relations(Relations).

%!  linear_relations(+Constraints, -Relations) is det.
%   Relations are the clpr relations that post Constraints: a strict comparison's closure, an about_equal/3
%   with no slack an equation. A side without variables is evaluated first and the amount joins it, so
%   that the bound posted on the other side is the number moved by the slack. An any/1 is a domain error:
%   it has no convex form.
linear_relations([], []).
linear_relations([clearly_less(A, B, Amount)|Constraints], [Relation|Relations]) :-
    Less is -Amount,
    at_most_relation(A, B, Less, Relation),
    linear_relations(Constraints, Relations).
linear_relations([at_most(A, B, Amount)|Constraints], [Relation|Relations]) :-
    at_most_relation(A, B, Amount, Relation),
    linear_relations(Constraints, Relations).
linear_relations([about_equal(A, B, Amount)|Constraints], Relations) :-
    (   Amount =:= 0
    ->  Relations = [A = B|More]
    ;   at_most_relation(A, B, Amount, Below),
        at_most_relation(B, A, Amount, Above),
        Relations = [Below, Above|More]
    ),
    linear_relations(Constraints, More).
linear_relations([any(Comparisons)|_], _) :-
    domain_error(convex_comparison, any(Comparisons)).

% at_most_relation(A, B, Amount, Relation): A =< B + Amount.
at_most_relation(A, B, Amount, Relation) :-
    (   ground(B)
    ->  Bound is B + Amount, Relation = (A =< Bound)
    ;   ground(A)
    ->  Bound is A - Amount, Relation = (Bound =< B)
    ;   Relation = (A =< B + Amount)
    ).
