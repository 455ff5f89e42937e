/*  The action models: the paper's extended STRIPS form (section 3), one clause per action of Table 1,

        action(Task, Hypothesis, Action, Pre, Add, Delete, Constraints)

    Pre:         literals that must hold for the action to be performed;
    Add:         literals that become true as a result of the action;
    Delete:      literals that are no longer true afterwards (a pattern with unbound arguments deletes
                 every literal it matches);
    Constraints: the physical limits the primitive goal must respect; the constraint solver
                 (solver.pl) turns them into numeric constraints.

    The models are shared by every task; what is the task's own comes from its module (task.pl): what
    holds while the task is still to do (in the tube task, the cube in the tube), what the tool action makes
    true and false (the cube out of the tube) and the limits of position_tool's pose. Task is the first
    argument of every call.

    The tool-use actions depend on the tool_pose(Handle, Hook, Cube, Place) hypothesis (Place the object
    of the task's place/1, the tube or the reach task's zone), which the learner changes from trial to
    trial: it is the second argument of every call, a clause (tool_pose(H, K, C, P) :- Body) or a list
    [tool_pose(H, K, C, P) | BodyLiterals]; the other actions ignore it. Its literals are split in two: the conditions, which must already hold when the tool is
    chosen (structural properties and the cube's situation), and the placement literals
    (vocabulary:tool_placement_literal/1), which only moving the tool makes true. position_tool requires
    the conditions and adds the placement; pull_cube requires the whole hypothesis.

    What the rest of the system needs to know of each action is read off the models, not listed again:
    action_name/2, uses_tool_pose/2 (the learner's known actions are the others) and keeps_tool_held/2.
*/
:- module(actions, [
    action/7,
    action_name/2,
    uses_tool_pose/2,
    keeps_tool_held/2,
    default_tool_pose_hypothesis/2,
    tool_pose_split/7
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(vocabulary).
:- use_module(task).

%!  default_tool_pose_hypothesis(+Task, -Clause) is det.
%   The paper's simplified hypothesis (section 3) for Task (its module's): in the tube task a hook at the
%   handle's back end, on the side the cube lies on, touching the cube's back face.
default_tool_pose_hypothesis(Task, Clause) :-
    task_default_hypothesis(Task, Clause).

%!  tool_pose_split(+Hypothesis, ?Handle, ?Hook, ?Cube, ?Tube, -Conditions, -Placement) is det.
%   The body literals of a fresh copy of Hypothesis for these arguments: Conditions must hold before the
%   tool is positioned; Placement is what positioning the tool makes true. Raises an error naming the
%   hypothesis if it is not a tool_pose clause, or naming the first body literal that is not a world
%   literal (vocabulary:world_literal/1).
tool_pose_split(Hypothesis, Handle, Hook, Cube, Place, Conditions, Placement) :-
    hypothesis_parts(Hypothesis, Head0, Literals0),
    copy_term(Head0-Literals0, tool_pose(Handle, Hook, Cube, Place)-Literals),
    partition(tool_placement_literal, Literals, Placement, Conditions).

% hypothesis_parts(Hypothesis, Head, Literals): the head and body literals of either form, checked.
hypothesis_parts(Hypothesis, _, _) :-
    var(Hypothesis),
    !,
    instantiation_error(Hypothesis).
hypothesis_parts((Head :- Body), Head, Literals) :-
    !,
    must_be_tool_pose_head(Head),
    conjunction_to_list(Body, Literals),
    maplist(must_be_world_literal, Literals).
hypothesis_parts([Head|Literals], Head, Literals) :-
    !,
    must_be_tool_pose_head(Head),
    must_be(list, Literals),
    maplist(must_be_world_literal, Literals).
hypothesis_parts(Hypothesis, _, _) :-
    type_error(tool_pose_hypothesis, Hypothesis).

% must_be_tool_pose_head(Head): Head is tool_pose/4, or a type error names it.
must_be_tool_pose_head(Head) :-
    (   nonvar(Head), Head = tool_pose(_, _, _, _)
    ->  true
    ;   type_error(tool_pose_head, Head)
    ).

% must_be_world_literal(Literal): Literal is a world literal, or a domain error names it.
must_be_world_literal(Literal) :-
    (   callable(Literal), world_literal(Literal)
    ->  true
    ;   domain_error(world_literal, Literal)
    ).

% conjunction_to_list(Body, Literals): a clause body as a list.
conjunction_to_list(true, []) :- !.
conjunction_to_list((A, B), Literals) :-
    !,
    conjunction_to_list(A, LA),
    conjunction_to_list(B, LB),
    append(LA, LB, Literals).
conjunction_to_list(Literal, [Literal]).


/* ---------------------------------------------------------------------------------------------
   The actions of Table 1
   --------------------------------------------------------------------------------------------- */

%!  action(+Task, +Hypothesis, ?Action, -Pre, -Add, -Delete, -Constraints) is nondet.
%   The model of Action (see the module comment) in Task with the tool_pose Hypothesis.
action(Task, Hypothesis, Action, Pre, Add, Delete, Constraints) :-
    model(Action, Task, Hypothesis, Pre, Add, Delete, Constraints).     % indexed on the action

%   find_tool(Tool, Handle): move the arm above the grasp point of Tool's Handle (IK, visual servoing):
%   the handle of one of the tool's two grasps, so the end of the handle the hand will take. Only needed
%   while the task is still to do (the cube in the tube) and the gripper is free. above_tool/2 is not
%   perceived: the controller reports it done.
model(find_tool(Tool, Handle), Task, _, Pre, [above_tool(Tool, Handle)], [above_tool(_, _)], []) :-
    task_pending(Task, _Cube, _Place, Pending),
    append(Pending, [tool(Tool), handle(Tool, Handle), gripper_empty], Pre).

%   grip_tool(Tool, Handle): close the gripper on the tool below it, in the grasp of Handle, if its handle
%   fits between the fingertips.
model(grip_tool(Tool, Handle), _, _,
       [above_tool(Tool, Handle), gripper_empty, graspable(Tool)],
       [gripping(Tool, Handle)],
       [gripper_empty],
       []).

%   position_tool(Tool, Hook, Cube, Place): move the held tool so that the placement part of the tool
%   pose holds (constraint solving, IK). The tool, in the grasp the hand holds it in (its Handle), must
%   satisfy the hypothesis' conditions already. The primitive goal must respect the task's limits (in the
%   tube task: the tool between the tube's walls, in front of its back wall, and the handle beside the
%   cube, not through it).
model(position_tool(Tool, Hook, Cube, Place), Task, Hypothesis, Pre, Placement, [away_from(Tool, Cube)], Limits) :-
    tool_pose_split(Hypothesis, Handle, Hook, Cube, Place, Conditions, Placement),
    task_pending(Task, Cube, Place, Pending),
    task_limits(Task, Tool, Handle, Cube, Place, Limits),
    append([[gripping(Tool, Handle), hook(Tool, Hook)], Pending, Conditions], Pre).

%   pull_cube(Tool, Hook, Cube, Place): draw the held tool towards the robot along the place's axis (IK),
%   bringing the cube with it (out of the tube; into the reach task's zone). Requires the whole tool pose.
model(pull_cube(Tool, Hook, Cube, Place), Task, Hypothesis, Pre, Achieved, Undone, []) :-
    tool_pose_split(Hypothesis, Handle, Hook, Cube, Place, Conditions, Placement),
    task_pending(Task, Cube, Place, Pending),
    task_achieved(Task, Cube, Place, Achieved),
    task_undone(Task, Cube, Place, Undone),
    append([[gripping(Tool, Handle), hook(Tool, Hook)], Pending, Conditions, Placement], Pre).

%   move_tool_away(Tool, Cube): lift the held tool clear of the cube (IK).
model(move_tool_away(Tool, Cube), _, _,
       [gripping(Tool, _), cube(Cube)],
       [away_from(Tool, Cube)],
       [touching(_, Cube, _)],
       []).

%   ungrip_tool(Tool): open the gripper, once the tool no longer rests against the cube.
model(ungrip_tool(Tool), _, _,
       [gripping(Tool, _), cube(Cube), away_from(Tool, Cube)],
       [gripper_empty],
       [gripping(Tool, _)],
       []).


/* ---------------------------------------------------------------------------------------------
   What the models say of each action
   --------------------------------------------------------------------------------------------- */

%!  action_name(+Task, ?Name) is nondet.
%   Name is the name of an action of Table 1, in the order of the models.
action_name(Task, Name) :-
    default_tool_pose_hypothesis(Task, Hypothesis),
    action(Task, Hypothesis, Action, _, _, _, _),
    functor(Action, Name, _).

%!  uses_tool_pose(+Task, ?Name) is nondet.
%   The model of action Name depends on the tool_pose hypothesis: it is not the same with the paper's
%   hypothesis as with the empty one. These are the tool-use actions, which learning shapes.
uses_tool_pose(Task, Name) :-
    action_name(Task, Name),
    default_tool_pose_hypothesis(Task, Hypothesis),
    model_of(Task, Name, Hypothesis, Model),
    model_of(Task, Name, [tool_pose(_, _, _, _)], Empty),
    Model \=@= Empty.

%!  keeps_tool_held(+Task, ?Name) is nondet.
%   Action Name needs the tool in the gripper and leaves it there: gripping/2 is among its
%   preconditions and none of its delete effects matches it. The gripper must hold the tool
%   throughout such an action.
keeps_tool_held(Task, Name) :-
    action_name(Task, Name),
    default_tool_pose_hypothesis(Task, Hypothesis),
    model_of(Task, Name, Hypothesis, model(_, Pre, _, Delete, _)),
    memberchk(gripping(_, _), Pre),
    \+ ( member(Pattern, Delete), Pattern = gripping(_, _) ).

% model_of(+Task, +Name, +Hypothesis, -Model): the model of the action called Name with Hypothesis, as
% model(Action, Pre, Add, Delete, Constraints).
model_of(Task, Name, Hypothesis, model(Action, Pre, Add, Delete, Constraints)) :-
    action(Task, Hypothesis, Action, Pre, Add, Delete, Constraints),
    functor(Action, Name, _),
    !.
