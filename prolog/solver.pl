/*  The constraint solver: the primitive goal of position_tool (section 4.3, Fig. 2a).

    The placement literals of the tool-pose hypothesis and the action's constraints become linear
    constraints, in library(clpr), on where the held tool goes in the frame U of the task's place (the
    tube's, the reach task's zone's; world.pl): the frame of the grasp the hand holds it in at (X, Y),
    its axes along U's (the handle along the place's axis, its back end, the end away from the hand,
    away from the robot: towards the tube's back wall). (X, Y) is the handle's centre, whatever the grasp.
    They are posted one literal at a time: the action's physical limits first (the tube's walls), then
    the placement literals. A literal whose constraints cannot hold together with those already posted,
    or that has no numeric form, is left out and reported ("the unsolved constraints are ignored"). Each
    of X and Y is then set to the middle of the interval the kept constraints leave it (the bound, if
    only one side is bounded; where the tool is now, if neither is), the choice with the most room on
    either side.

    Numeric forms: geometry.pl's meaning of each literal, with every part's box (in the grasp's frame) moved to (X, Y) in
    U, the cube's and the tube's boxes in U, and the slack slack(T, 0), T the perception tolerance: contact
    and containment exact, every clear comparison by the tolerance. The action's constraints are the
    task's limits (task:task_limits/6), their numeric forms its task_constraint/5. The tube task's:
      between_walls(Tool, Tube)     the whole tool between the side walls (y);
      before_back_wall(Tool, Tube)  the whole tool in front of the back wall (x);
      beside(Handle, Cube, Tube)    the handle on the open side of the cube (the side away from the
                                    wall the cube is against), not across it.
*/
:- module(solver, [
    position_goal/5,
    solve_placement/4
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(clpr)).
:- use_module(world).
:- use_module(geometry, [meaning/3, post/1]).
:- use_module(actions).
:- use_module(task, [task_constraint/5]).

%!  position_goal(+Task, +Hypothesis, +World, +Action, -Pose) is det.
%   Pose is the primitive goal of Action, position_tool(Tool, Hook, Cube, Place), of Task in World
%   (world.pl's term), with the tool_pose Hypothesis (actions.pl):
%       pose(X, Y, Dropped)     put the frame of the grasp the tool is held in at (X, Y) in Place's
%                               frame, aligned with it; Dropped lists the constraint literals that
%                               were left out;
%       no_pose(Why)            nothing to move to: Why is preconditions_false (the action's
%                               preconditions do not hold in the world) or dropped(Literals), when
%                               not one constraint could be kept.
%   An error names an argument of Action that is not an object of the world.
position_goal(Task, Hypothesis, World, Action, Pose) :-
    must_be_position_action(Action),
    Action = position_tool(Tool, _, _, Place),
    world_view(Task, World, Place, View),
    forall(arg(_, Action, Id), must_be_known_object(View, Id)),
    view_state(View, State),
    action(Task, Hypothesis, Action, Pre, Placement, _, Constraints),
    (   holds_all(Pre, State)
    ->  append(Constraints, Placement, Literals),
        placement(View-State, Tool, Literals, Pose)
    ;   Pose = no_pose(preconditions_false)
    ).

% must_be_position_action(Action): Action is a ground position_tool/4, or a domain error names it.
must_be_position_action(Action) :-
    (   nonvar(Action), Action = position_tool(_, _, _, _), ground(Action)
    ->  true
    ;   domain_error(position_tool_action, Action)
    ).

must_be_known_object(View, Id) :-
    (   known_object(View, Id)
    ->  true
    ;   existence_error(object, Id)
    ).

% holds_all(Literals, State): the literals hold in the state, under one binding.
holds_all([], _).
holds_all([Literal|Literals], State) :-
    member(Literal, State),
    holds_all(Literals, State).

%!  solve_placement(+View, +Tool, +Literals, -Pose) is det.
%   Pose is pose(X, Y, Dropped) or no_pose(dropped(Literals)), as for position_goal/4, for the constraint
%   literals Literals, posted in their order, on the boxes of View (world:world_view/3) when Tool moves,
%   in the grasp the view has it held in (grasp 1 if it is not held).
solve_placement(View, Tool, Literals, Pose) :-
    view_state(View, State),
    placement(View-State, Tool, Literals, Pose).

% placement(Scene, Tool, Literals, Pose): solve_placement/4 in Scene, the view and its abstract state.
placement(Scene, Tool, Literals, Pose) :-
    Scene = _-State,
    (   memberchk(gripping(Tool, Handle), State) -> grasp_name(Tool, Grasp, Handle) ; Grasp = 1 ),
    post_literals(Literals, Scene, at(Grasp, X, Y), Kept, Dropped),
    (   Kept == []
    ->  Pose = no_pose(dropped(Dropped))
    ;   Scene = View-_,
        tool_frame_pose(View, Tool, pose(X0, Y0, _)),
        settle(X, X0),
        settle(Y, Y0),
        Pose = pose(X, Y, Dropped)
    ).

% post_literals(Literals, Scene, At, Kept, Dropped): posts each literal whose constraints are consistent
% with those posted before it; the others are Dropped.
post_literals([], _, _, [], []).
post_literals([Literal|Literals], Scene, At, Kept, Dropped) :-
    (   constraints_of(Literal, Scene, At, Constraints),
        post(Constraints)
    ->  Kept = [Literal|Kept1], Dropped = Dropped1
    ;   Kept = Kept1, Dropped = [Literal|Dropped1]
    ),
    post_literals(Literals, Scene, At, Kept1, Dropped1).

% settle(V, Now): fixes V at the middle of its feasible interval (see the module comment); Now is where
% it is, the choice when neither side is bounded.
settle(V, Now) :-
    (   inf(V, Low)
    ->  (   sup(V, High) -> Value is (Low + High) / 2 ; Value = Low )
    ;   (   sup(V, High) -> Value = High ; Value = Now )
    ),
    { V = Value }.

% moved(View, Id, at(Grasp, X, Y), Box): the box of a tool or a part (in the frame of Grasp) with that
% frame at (X, Y), as clpr expressions.
moved(View, Id, at(Grasp, X, Y), box(X0 + X, Y0 + Y, X1 + X, Y1 + Y)) :-
    tool_frame_box(View, Grasp, Id, box(X0, Y0, X1, Y1)).

% constraints_of(Literal, View-State, At, Constraints): the linear constraints that make Literal hold once
% the held tool is at At. Fails for a literal with no numeric form.
constraints_of(Literal, View-State, At, Constraints) :-
    boxes_in_place(Literal, View-State, At, Meaning),
    tolerance(T),
    meaning(Meaning, slack(T, 0), Constraints).

% boxes_in_place(Literal, View-State, At, Meaning): Literal with the boxes of its objects in U, the held
% tool's at At, in place of their names (and beside's cube side, from the state).
boxes_in_place(touching(Part, Cube, Face), View-_, At, touching(PartBox, CubeBox, Face)) :-
    moved(View, Part, At, PartBox),
    frame_box(View, Cube, CubeBox).
boxes_in_place(in_free_space(Part, Tube), View-_, At, in_free_space(PartBox, FreeBox)) :-
    moved(View, Part, At, PartBox),
    free_space_box(View, Tube, FreeBox).
boxes_in_place(Limit, View-State, At, Meaning) :-
    view_task(View, Task),
    task_constraint(Task, Limit, State, Boxes, Meaning),
    maplist(box_in_place(View, At), Boxes).

% box_in_place(View, At, Box): the box a task's constraint asks for (task:task_constraint/5).
box_in_place(View, At, moved(Id, Box)) :- moved(View, Id, At, Box).
box_in_place(View, _, box(Id, Box)) :- frame_box(View, Id, Box).
box_in_place(View, _, free(Id, Box)) :- free_space_box(View, Id, Box).
