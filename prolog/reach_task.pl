/*  The reach task: bring a cube that lies out of the arm's reach within reach, into the zone drawn on the
    table nearer the robot, past a low wall that stands against one of the cube's sides.

    The task module's predicates are tube_task.pl's (its module comment says what each is for); their
    numeric meanings are clauses of geometry:meaning/3.

    The place the tool pose is relative to is the zone: its frame U, as perception reports it, is at its
    centre with +x along its length the way away from the robot, towards the cube beyond its far edge
    (docs/conventions.md). Judged by the cube's centre in U:
      within_reach(Cube, Zone)    inside the zone's rectangle (the goal: the judge's test);
      out_of_reach(Cube, Zone)    clearly beyond the zone's far edge (+x);
      against_wall(Cube, Side)    a wall stands against the cube's Side face (left: +y of U), the cube's
                                  other side the open one, where a tool can come down.
    The cube is dragged towards the robot: pull_cube's drag, learned from the teacher's demonstration.
*/
:- module(reach_task, [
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
:- use_module(geometry, [inside/3, centre_x/2, meaning/3]).
:- use_module(vocabulary, [value_kind/2]).

goal(within_reach(cube, zone)).

place(zone).

pending(Cube, Zone, [out_of_reach(Cube, Zone)]).

achieved(Cube, Zone, [within_reach(Cube, Zone)]).

undone(Cube, Zone, [out_of_reach(Cube, Zone)]).

nothing_to_do(nothing_out_of_reach).

%   The handle comes down on the cube's open side, not through the cube or the wall.
limits(_, Handle, Cube, Zone, [beside(Handle, Cube, Zone)]).

constraint(beside(Handle, Cube, _), State, [moved(Handle, Box), box(Cube, CubeBox)], beside(Box, CubeBox, Side)) :-
    memberchk(against_wall(Cube, Side), State).

situation(within_reach(C, Z), C-Box, [area(zone, Z, Zone)], within_reach(Box, Zone)).
situation(out_of_reach(C, Z), C-Box, [area(zone, Z, Zone)], out_of_reach(Box, Zone)).
situation(against_wall(C, Side), C-Box, [area(wall, _, Wall)], against_wall(Box, Wall, Side)).

%   A hook at the handle's back end, on the side of the wall, touching the cube's far face.
default_hypothesis((tool_pose(Handle, Hook, Cube, _Zone) :-
    attached_end(Handle, Hook, back),
    against_wall(Cube, Side),
    attached_side(Handle, Hook, Side),
    touching(Hook, Cube, back))).


/* ---------------------------------------------------------------------------------------------
   The numeric meaning of the situation literals (geometry.pl's style)
   --------------------------------------------------------------------------------------------- */

%     within_reach(CubeBox, ZoneBox)         the cube's centre within the zone's box (no slack: the
%                                            judge's test);
%     out_of_reach(CubeBox, ZoneBox)         its centre clearly beyond the zone's far edge (max x);
%     against_wall(CubeBox, WallBox, Side)   the wall touches the cube's left (+y) or right face
%                                            (geometry's touching/3, the wall as the part).
:- multifile geometry:meaning/3.

geometry:meaning(within_reach(Cube, Zone), _, Constraints) :-
    inside(Cube, Zone, Constraints).
geometry:meaning(out_of_reach(Cube, box(_, _, X1, _)), slack(Clearly, _), [clearly_less(X1, X, Clearly)]) :-
    centre_x(Cube, X).
geometry:meaning(against_wall(Cube, Wall, Side), Slack, Constraints) :-
    value_kind(Side, side),
    meaning(touching(Wall, Cube, Side), Slack, Constraints).
