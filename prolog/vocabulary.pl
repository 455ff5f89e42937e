/*  The vocabulary of the abstract layer, stated once: every kind of literal the abstract state can hold, the
    words that stand in a literal's argument in place of an object, and which literals type the objects.

    Every other module takes these facts from here (world, actions, planner, learner; the ILP core knows no
    literal by name). The Python side's words are in systems/messages.py; tests/systems/test_messages.py checks that the
    two agree.

    Literal kinds:
      type        what an object is: the typing of an example, never a condition of a hypothesis;
      situation   where the cube is relative to the task's place: the tube, or the reach task's zone and wall
                  (each task's are in its module, tube_task.pl and reach_task.pl, with their meanings);
      structure   how a tool is made: which end and side of its handle a hook is on, the parts' sizes against
                  each other and against the tube, and whether its handle fits between the gripper's fingertips.
                  A tool has a handle object for each of its two grasps (world.pl): the handle as the hand
                  would hold it, at one end or the other, and the ends and sides are stated for that grasp;
      placement   where a tool's parts are relative to the cube and the tube: what moving the tool makes true
                  (position_tool's effects), so the constraint solver's business;
      gripper     what the robot holds, and in which grasp.
*/
:- module(vocabulary, [
    literal_kind/2,
    world_literal/1,
    type_literal/1,
    typed_object/2,
    tool_placement_literal/1,
    value_kind/2,
    cube_face/1,
    qualitative_value/1,
    object_kind/1
]).

%!  literal_kind(?Template, ?Kind) is nondet.
%   Template is the most general form of a literal the abstract state can hold, of Kind (see above).
literal_kind(cube(_), type).
literal_kind(tube(_), type).
literal_kind(wall(_), type).
literal_kind(zone(_), type).
literal_kind(tool(_), type).
literal_kind(part_of(_, _), type).
literal_kind(handle(_, _), type).
literal_kind(hook(_, _), type).
literal_kind(in_tube(_, _), situation).
literal_kind(in_tube_side(_, _, _), situation).
literal_kind(in_tube_depth(_, _, _), situation).
literal_kind(out_of_tube(_, _), situation).
literal_kind(out_of_reach(_, _), situation).
literal_kind(within_reach(_, _), situation).
literal_kind(against_wall(_, _), situation).
literal_kind(attached_end(_, _, _), structure).
literal_kind(attached_side(_, _, _), structure).
literal_kind(narrower(_, _), structure).
literal_kind(wider(_, _), structure).
literal_kind(longer(_, _), structure).
literal_kind(shorter(_, _), structure).
literal_kind(fits_across(_, _), structure).
literal_kind(graspable(_), structure).
literal_kind(touching(_, _, _), placement).
literal_kind(in_free_space(_, _), placement).
literal_kind(away_from(_, _), placement).
literal_kind(gripping(_, _), gripper).
literal_kind(gripper_empty, gripper).

%!  world_literal(?Template) is nondet.
%   Template is the most general form of each literal the abstract state can hold.
world_literal(Template) :- literal_kind(Template, _).

%!  type_literal(?Literal) is nondet.
%   Literal says what an object is (cube/1, tube/1, wall/1, zone/1, tool/1, part_of/2, handle/2, hook/2).
type_literal(Literal) :- literal_kind(Literal, type).

%!  typed_object(?Literal, ?Id) is nondet.
%   The type literal Literal types the object Id: the cube, the tube, the wall, the zone, a tool, or a part of
%   a tool.
typed_object(cube(Id), Id).
typed_object(tube(Id), Id).
typed_object(wall(Id), Id).
typed_object(zone(Id), Id).
typed_object(tool(Id), Id).
typed_object(part_of(Id, _), Id).
typed_object(handle(_, Id), Id).
typed_object(hook(_, Id), Id).

%!  tool_placement_literal(?Literal) is nondet.
%   Literal says where a tool's part is relative to the scene, so moving the tool makes it true
%   (position_tool's effects); every other literal of a tool-pose hypothesis must already hold.
tool_placement_literal(Literal) :- literal_kind(Literal, placement).

%!  value_kind(?Value, ?Kind) is nondet.
%   Value is a word a literal takes in place of an object, of Kind: a hook's end of its handle, a side (of a
%   handle, of the tube, of the cube), the half of the tube the cube lies in. Kind names the variable that
%   generalises such words in a hypothesis (Side, End, Depth).
value_kind(back, end).
value_kind(front, end).
value_kind(middle, end).
value_kind(left, side).
value_kind(right, side).
value_kind(shallow, depth).
value_kind(deep, depth).

%!  cube_face(?Face) is nondet.
%   The faces of the cube a tool's part can touch (touching/3): the words of the tube's frame for them, its
%   ends' (back, front) and sides' (left, right).
cube_face(back).
cube_face(front).
cube_face(left).
cube_face(right).

%!  qualitative_value(?Value) is nondet.
%   Value is a word of value_kind/2, not an object (semidet when Value is bound).
qualitative_value(Value) :- nonvar(Value), !, once(value_kind(Value, _)).
qualitative_value(Value) :- value_kind(Value, _).

%!  object_kind(?Kind) is nondet.
%   The kinds of objects perception reports.
object_kind(cube).
object_kind(tube).
object_kind(tool).
object_kind(wall).     % the reach task's low block against the cube
object_kind(zone).     % the reach task's zone drawn on the table
object_kind(unknown).  % a shape perception cannot place in a class: it has no literals
