/*  The action models: the paper's extended STRIPS form (section 3), one clause per action of Table 1,

        action(Action, Pre, Add, Delete, Constraints)

    Pre:         literals that must hold for the action to be performed;
    Add:         literals that become true as a result of the action;
    Delete:      literals that are no longer true afterwards (a pattern with unbound arguments deletes
                 every literal it matches);
    Constraints: the physical limits the primitive goal must respect; the constraint solver
                 (solver.pl) turns them into numeric constraints.

    The tool-use actions depend on the tool_pose(Handle, Hook, Cube, Tube) hypothesis, which the
    learner replaces at run time (set_tool_pose_hypothesis/1). Its literals are split in two:
    the conditions, which must already hold when the tool is chosen (structural properties and the
    cube's situation), and the placement literals (vocabulary:tool_placement_literal/1), which only moving
    the tool makes true. position_tool requires the conditions and adds the placement; pull_cube
    requires the whole hypothesis.
*/
:- module(actions, [
    action/5,
    tool_pose/4,
    tool_pose_hypothesis/1,
    set_tool_pose_hypothesis/1,
    default_tool_pose_hypothesis/1,
    reset_tool_pose_hypothesis/0,
    tool_pose_split/6
]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(world).
:- use_module(vocabulary).

%!  tool_pose(?Handle, ?Hook, ?Cube, ?Tube) is nondet.
%   The current hypothesis of the tool pose that lets Hook, on Handle, pull Cube out of Tube: one
%   dynamic clause, replaced by set_tool_pose_hypothesis/1. Called directly, it is evaluated on the
%   current world. It starts as default_tool_pose_hypothesis/1.
:- dynamic tool_pose/4.

%!  default_tool_pose_hypothesis(-Clause) is det.
%   The paper's simplified hypothesis (section 3): a hook at the handle's back end, on the side the
%   cube lies on, touching the cube's back face.
default_tool_pose_hypothesis((tool_pose(Handle, Hook, Cube, Tube) :-
    attached_end(Handle, Hook, back),
    in_tube_side(Cube, Tube, Side),
    attached_side(Handle, Hook, Side),
    touching(Hook, Cube, back))).

%!  reset_tool_pose_hypothesis is det.
%   Puts the default hypothesis back.
reset_tool_pose_hypothesis :-
    default_tool_pose_hypothesis(Clause),
    set_tool_pose_hypothesis(Clause).

:- initialization(reset_tool_pose_hypothesis).

%!  tool_pose_hypothesis(-Clause) is det.
%   Clause is the current hypothesis as a term (tool_pose(Handle, Hook, Cube, Tube) :- Body).
tool_pose_hypothesis((Head :- Body)) :-
    Head = tool_pose(_, _, _, _),
    clause(Head, Body),
    !.

%!  set_tool_pose_hypothesis(+Hypothesis) is det.
%   Replaces the hypothesis. Hypothesis is a clause (tool_pose(H, K, C, T) :- Body) or a list
%   [tool_pose(H, K, C, T) | BodyLiterals]. Every body literal must be a world literal
%   (vocabulary:world_literal/1); otherwise nothing changes and an error names the literal.
set_tool_pose_hypothesis(Hypothesis) :-
    hypothesis_parts(Hypothesis, Head, Literals),
    maplist(must_be_world_literal, Literals),
    list_to_conjunction(Literals, Body),
    retractall(tool_pose(_, _, _, _)),
    assertz((Head :- Body)).

% hypothesis_parts(Hypothesis, Head, Literals): the head and body literals of either form.
hypothesis_parts(Hypothesis, _, _) :-
    var(Hypothesis),
    !,
    instantiation_error(Hypothesis).
hypothesis_parts((Head :- Body), Head, Literals) :-
    !,
    must_be_tool_pose_head(Head),
    conjunction_to_list(Body, Literals).
hypothesis_parts([Head|Literals], Head, Literals) :-
    !,
    must_be_tool_pose_head(Head),
    must_be(list, Literals).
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

% conjunction_to_list(Body, Literals), list_to_conjunction(Literals, Body): a clause body both ways.
conjunction_to_list(true, []) :- !.
conjunction_to_list((A, B), Literals) :-
    !,
    conjunction_to_list(A, LA),
    conjunction_to_list(B, LB),
    append(LA, LB, Literals).
conjunction_to_list(Literal, [Literal]).

list_to_conjunction([], true).
list_to_conjunction([Literal], Literal) :- !.
list_to_conjunction([Literal|Literals], (Literal, Rest)) :-
    list_to_conjunction(Literals, Rest).

%!  tool_pose_split(?Handle, ?Hook, ?Cube, ?Tube, -Conditions, -Placement) is det.
%   The body literals of the current hypothesis for these arguments: Conditions must hold before the
%   tool is positioned; Placement is what positioning the tool makes true.
tool_pose_split(Handle, Hook, Cube, Tube, Conditions, Placement) :-
    tool_pose_hypothesis((tool_pose(Handle, Hook, Cube, Tube) :- Body)),
    conjunction_to_list(Body, Literals),
    partition(tool_placement_literal, Literals, Placement, Conditions).


/* ---------------------------------------------------------------------------------------------
   The actions of Table 1
   --------------------------------------------------------------------------------------------- */

%   find_tool(Tool): move the arm above Tool (IK, visual servoing). Only needed while a cube is in the
%   tube and the gripper is free. above_tool/1 is not perceived: the controller reports it done.
action(find_tool(Tool),
       [in_tube(_Cube, _Tube), tool(Tool), gripper_empty],
       [above_tool(Tool)],
       [above_tool(_)],
       []).

%   grip_tool(Tool): close the gripper on the tool below it.
action(grip_tool(Tool),
       [above_tool(Tool), gripper_empty],
       [gripping(Tool)],
       [gripper_empty],
       []).

%   position_tool(Tool, Hook, Cube, Tube): move the held tool so that the placement part of the tool
%   pose holds (constraint solving, IK). The tool must satisfy the hypothesis' conditions already.
%   The primitive goal must keep the tool between the tube's walls, in front of its back wall, and
%   the handle beside the cube, not through it.
action(position_tool(Tool, Hook, Cube, Tube), Pre, Placement, [away_from(Tool, Cube)],
       [between_walls(Tool, Tube), before_back_wall(Tool, Tube), beside(Handle, Cube, Tube)]) :-
    tool_pose_split(Handle, Hook, Cube, Tube, Conditions, Placement),
    append([gripping(Tool), handle(Tool, Handle), hook(Tool, Hook), in_tube(Cube, Tube)], Conditions, Pre).

%   pull_cube(Tool, Hook, Cube, Tube): draw the held tool out along the tube's axis (IK), bringing the
%   cube out with it. Requires the whole tool pose.
action(pull_cube(Tool, Hook, Cube, Tube), Pre, [out_of_tube(Cube, Tube)],
       [in_tube(Cube, Tube), in_tube_side(Cube, Tube, _), in_tube_depth(Cube, Tube, _),
        in_free_space(_, Tube)],
       []) :-
    tool_pose_split(Handle, Hook, Cube, Tube, Conditions, Placement),
    append([[gripping(Tool), handle(Tool, Handle), hook(Tool, Hook), in_tube(Cube, Tube)],
            Conditions, Placement], Pre).

%   move_tool_away(Tool, Cube): lift the held tool clear of the cube (IK).
action(move_tool_away(Tool, Cube),
       [gripping(Tool), cube(Cube)],
       [away_from(Tool, Cube)],
       [touching(_, Cube, _)],
       []).

%   ungrip_tool(Tool): open the gripper, once the tool no longer rests against the cube.
action(ungrip_tool(Tool),
       [gripping(Tool), cube(Cube), away_from(Tool, Cube)],
       [gripper_empty],
       [gripping(Tool)],
       []).
