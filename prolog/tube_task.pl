/*  The tube task (the paper's): pull the cube out of a narrow tube.

    A task module states what the rest of the abstract layer needs to know of its task, and nothing
    else names it (task.pl dispatches to it by the task's name). Every task module exports the same
    predicates:

      goal(Goal)                    the literal that holds once the task is done, of perception's ids;
      place(Kind)                   the kind of the object the tool pose is relative to: the fourth
                                    object of tool_pose(Handle, Hook, Cube, Place), a type of the
                                    examples, and the frame the situation, the placement and the
                                    solver's pose are stated in (world.pl);
      pending(Cube, Place, Ls)      what holds while the task is still to do (find_tool's and the
                                    tool actions' preconditions; the learner's examples are made of
                                    the states where it holds);
      achieved(Cube, Place, Ls)     what the tool action makes true (pull_cube's add effects);
      undone(Cube, Place, Ps)       what it makes false (pull_cube's delete patterns);
      nothing_to_do(Reason)         the planner's reason when nothing is pending;
      limits(Tool, Handle, Cube, Place, Ls)
                                    the physical limits position_tool's pose must respect;
      constraint(Limit, State, Boxes, Meaning)
                                    a limit's numeric form: Meaning, a literal of geometry:meaning/3,
                                    on the Boxes the solver gives (moved(Id, Box): a held tool's or
                                    its part's box where it is put; box(Id, Box): the cube's, a
                                    wall's or a zone's; free(Id, Box): a tube's free space), its values
                                    read off State;
      situation(Literal, Cube-CubeBox, Boxes, Meaning)
                                    a situation literal of the task about Cube, which holds when the
                                    meaning does on Boxes (outer(Id, Box): a tube's footprint;
                                    area(Kind, Id, Box)), in world.pl's view;
      default_hypothesis(Clause)    the paper's simplified tool_pose clause for the task.

    Their numeric meanings are clauses of geometry:meaning/3, stated here in geometry.pl's style.

    The tube's frame U is at the middle of its mouth, its +x along its axis into the tube; the cube's
    situation is judged by its centre against the tube's outer box: in it (in_tube), on which side of
    the axis (in_tube_side), in which half (in_tube_depth), or clearly in front of the mouth
    (out_of_tube).
*/
:- module(tube_task, [
    goal/1,
    place/1,
    pending/3,
    achieved/3,
    undone/3,
    nothing_to_do/1,
    limits/5,
    constraint/4,
    situation/4,
    default_hypothesis/1
]).

:- use_module(library(lists)).
:- use_module(geometry, [inside/3, centre_x/2, centre_y/2, side_of/5]).

goal(out_of_tube(cube, tube)).

place(tube).

pending(Cube, Tube, [in_tube(Cube, Tube)]).

achieved(Cube, Tube, [out_of_tube(Cube, Tube)]).

undone(Cube, Tube, [in_tube(Cube, Tube), in_tube_side(Cube, Tube, _), in_tube_depth(Cube, Tube, _),
                    in_free_space(_, Tube)]).

nothing_to_do(nothing_in_tube).

%   The pose must keep the tool between the tube's walls, in front of its back wall, and the handle beside
%   the cube, not through it.
limits(Tool, Handle, Cube, Tube, [between_walls(Tool, Tube), before_back_wall(Tool, Tube), beside(Handle, Cube, Tube)]).

constraint(between_walls(Tool, Tube), _, [moved(Tool, Box), free(Tube, Free)], between_walls(Box, Free)).
constraint(before_back_wall(Tool, Tube), _, [moved(Tool, Box), free(Tube, Free)], before_back_wall(Box, Free)).
constraint(beside(Handle, Cube, Tube), State, [moved(Handle, Box), box(Cube, CubeBox)], beside(Box, CubeBox, Side)) :-
    memberchk(in_tube_side(Cube, Tube, Side), State).

situation(in_tube(C, U), C-Box, [outer(U, Outer)], in_tube(Box, Outer)).
situation(in_tube_side(C, U, Side), C-Box, [outer(U, Outer)], in_tube_side(Box, Outer, Side)).
situation(in_tube_depth(C, U, Depth), C-Box, [outer(U, Outer)], in_tube_depth(Box, Outer, Depth)).
situation(out_of_tube(C, U), C-Box, [outer(U, Outer)], out_of_tube(Box, Outer)).

%   A hook at the handle's back end, on the side the cube lies on, touching the cube's back face.
default_hypothesis((tool_pose(Handle, Hook, Cube, Tube) :-
    attached_end(Handle, Hook, back),
    in_tube_side(Cube, Tube, Side),
    attached_side(Handle, Hook, Side),
    touching(Hook, Cube, back))).


/* ---------------------------------------------------------------------------------------------
   The numeric meaning of the situation literals (geometry.pl's style)
   --------------------------------------------------------------------------------------------- */

%     in_tube(CubeBox, TubeBox)                     the cube's centre within the tube's box (no slack:
%                                                   the box is the tube's outer one);
%     in_tube_side(CubeBox, TubeBox, Side)          in the tube, its centre clearly left (+y) or right
%                                                   (-y) of the tube's axis;
%     in_tube_depth(CubeBox, TubeBox, Depth)        in the tube, its centre clearly in the front half
%                                                   (shallow), or not (deep);
%     out_of_tube(CubeBox, TubeBox)                 its centre clearly in front of the mouth (min x).
:- multifile geometry:meaning/3.

geometry:meaning(in_tube(Cube, Tube), _, Constraints) :-
    inside(Cube, Tube, Constraints).
geometry:meaning(in_tube_side(Cube, Tube, Side), slack(Clearly, _), Constraints) :-
    inside(Cube, Tube, Inside),
    centre_y(Cube, Y),
    centre_y(Tube, Axis),
    side_of(Side, Axis, Y, Clearly, Comparison),
    append(Inside, [Comparison], Constraints).
geometry:meaning(in_tube_depth(Cube, Tube, Depth), Slack, Constraints) :-
    inside(Cube, Tube, Inside),
    centre_x(Cube, X),
    centre_x(Tube, Middle),
    depth_of(Depth, X, Middle, Slack, Comparison),
    append(Inside, [Comparison], Constraints).
geometry:meaning(out_of_tube(Cube, box(X0, _, _, _)), slack(Clearly, _), [clearly_less(X, X0, Clearly)]) :-
    centre_x(Cube, X).

% depth_of(Depth, X, Middle, Slack, Comparison): X is in the front half (shallow) or not (deep).
depth_of(shallow, X, Middle, slack(Clearly, _), clearly_less(X, Middle, Clearly)).
depth_of(deep, X, Middle, slack(_, Within), at_most(Middle, X, Within)).
