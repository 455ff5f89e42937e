/*  The planner: breadth-first forward search over the STRIPS models of actions.pl.

    A state is a list of ground literals, the abstract state (world:abstract_state/2), with the type
    literals (tool/1, handle/2, ...) in it. Search never revisits a state, so it finds a shortest plan
    and, as the reachable states are finite, ends with an answer either way. Preconditions are matched
    against the state alone: the tool-pose conditions must hold in it for the chosen tool, the placement
    literals only become true through position_tool's effects.

    No action makes or unmakes what an object is or how a tool is made (the type and structure literals
    of vocabulary.pl), so the search carries those once, beside the few literals actions change.

    Every task ends with the gripper empty: the robot puts the tool down after using it (Table 1 ends
    with ungrip_tool), so that literal is added to the goal asked for.

    Every call takes the task (task.pl), whose action models it plans with, and the tool_pose hypothesis the
    tool-use actions use (actions.pl).
*/
:- module(planner, [
    plan/5,
    planned_effects/5
]).

:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(ordsets)).
:- use_module(actions).
:- use_module(vocabulary, [literal_kind/2, qualitative_value/1, typed_object/2]).
:- use_module(task, [task_pending/4, task_nothing_to_do/2]).

%!  max_plan_length(-Length) is det.
%   The longest plan searched for: a guard, well above Table 1's six actions.
max_plan_length(12).

%!  plan(+Task, +Hypothesis, +State, +Goal, -Result) is det.
%   Result is plan(Actions), a shortest sequence of ground actions of Task that takes State to one where
%   the goal literal (or list of literals) Goal holds and the gripper is empty, or no_plan(Reason):
%       no_tool                        the state has no tool;
%       Nothing                        nothing is left to do (the task's nothing_to_do/1: in the tube
%                                      task nothing_in_tube, no cube is in a tube);
%       no_tool_satisfies(tool_pose)   no tool, hook, cube and tube meet the hypothesis' conditions;
%       not_graspable(Tools)           the tools that meet them (sorted) are too wide for the gripper;
%       no_plan_within(Length)         anything else.
%   Goal must be ground and name only objects of State; otherwise an error names the literal.
plan(Task, Hypothesis, State0, Goal, Result) :-
    must_be(list, State0),
    goal_literals(Goal, Literals),
    sort(State0, State),
    maplist(check_goal_literal(State), Literals),
    sort([gripper_empty|Literals], TaskGoal),
    tool_pose_split(Hypothesis, _, _, _, _, _, _),            % a malformed hypothesis is an error here
    split_state(State, Static, Fluents),
    (   search(Task-Hypothesis, Static, Fluents, TaskGoal, Actions)
    ->  Result = plan(Actions)
    ;   no_plan_reason(Task, Hypothesis, State, Reason),
        Result = no_plan(Reason)
    ).

% goal_literals(Goal, Literals): the goal as a list of literals.
goal_literals(Goal, Literals) :-
    (   is_list(Goal) -> Literals = Goal ; Literals = [Goal] ).

% check_goal_literal(State, Literal): the goal Literal is ground and its objects are in State.
check_goal_literal(State, Literal) :-
    must_be(ground, Literal),
    must_be(callable, Literal),
    forall(( arg(_, Literal, Id), atom(Id), \+ qualitative_value(Id) ),
           must_name_an_object(State, Id, Literal)).

% must_name_an_object(State, Id, Literal): Id, an argument of the goal Literal, is an object of State.
must_name_an_object(State, Id, Literal) :-
    (   state_object(State, Id)
    ->  true
    ;   existence_error(object, Id, goal(Literal))
    ).

% state_object(State, Id): State has a type literal for Id.
state_object(State, Id) :-
    member(Literal, State),
    typed_object(Literal, Id),
    !.

% split_state(State, Static, Fluents): the sorted State's literals no action changes, and the others.
split_state(State, Static, Fluents) :-
    partition(static_literal, State, Static, Fluents).

static_literal(Literal) :-
    literal_kind(Literal, Kind),
    !,
    ( Kind == type ; Kind == structure ).

% transition(Task-Hypothesis, Static, Fluents, Action, Added, Next): Action's preconditions hold in the
% state Static + Fluents; Added are its (ground) add effects and Next the fluents it leads to: those matching
% a delete pattern removed, then the add effects added.
transition(Task-Hypothesis, Static, Fluents, Action, Added, Next) :-
    action(Task, Hypothesis, Action, Pre, Add, Delete, _),
    satisfied(Pre, Static, Fluents),
    must_be_ground_effects(Action, Add),
    exclude(matches_any(Delete), Fluents, Kept),
    sort(Add, Added),
    ord_union(Kept, Added, Next).

% satisfied(Literals, Static, Fluents): every literal unifies with one of the state, under one binding.
satisfied([], _, _).
satisfied([Literal|Literals], Static, Fluents) :-
    (   static_literal(Literal)
    ->  member(Literal, Static)
    ;   member(Literal, Fluents)
    ),
    satisfied(Literals, Static, Fluents).

% must_be_ground_effects(Action, Add): the action and its add effects are ground, or a domain error
% names them (a hypothesis with a placement variable no condition binds).
must_be_ground_effects(Action, Add) :-
    (   ground(Action-Add)
    ->  true
    ;   domain_error(ground_action_and_effects, Action-Add)
    ).

% matches_any(Patterns, Literal): Literal is an instance of one of the delete patterns.
matches_any(Patterns, Literal) :-
    member(Pattern, Patterns),
    \+ Pattern \= Literal,
    !.

% search(Task-Hypothesis, Static, Fluents, Goal, Actions): breadth first, one layer of states per plan
% length.
search(Model, Static, Fluents, Goal, Actions) :-
    list_to_assoc([Fluents-seen], Seen),
    breadth_first([Fluents-[]], search(Model, Static, Goal), Seen, 0, Reversed),
    reverse(Reversed, Actions).

breadth_first(Layer, search(_, Static, Goal), _, _, Reversed) :-
    member(Fluents-Reversed, Layer),
    goal_holds(Goal, Static, Fluents),
    !.
breadth_first(Layer, Search, Seen0, Length, Reversed) :-
    Layer \== [],
    max_plan_length(Max),
    Length < Max,
    expand_layer(Layer, Search, Seen0, Seen, Next),
    Length1 is Length + 1,
    breadth_first(Next, Search, Seen, Length1, Reversed).

goal_holds([], _, _).
goal_holds([Literal|Literals], Static, Fluents) :-
    (   memberchk(Literal, Fluents) -> true ; memberchk(Literal, Static) ),
    goal_holds(Literals, Static, Fluents).

% expand_layer(Layer, Search, Seen0, Seen, Next): Next holds every state one action away from Layer that
% was not seen before, with its reversed plan.
expand_layer([], _, Seen, Seen, []).
expand_layer([Fluents-Reversed|Layer], Search, Seen0, Seen, Next) :-
    Search = search(Model, Static, _),
    findall(Action-Succ, transition(Model, Static, Fluents, Action, _, Succ), Moves),
    foldl(keep_unseen(Reversed), Moves, Seen0-Next, Seen1-Rest),
    expand_layer(Layer, Search, Seen1, Seen, Rest).

% keep_unseen(Reversed, Action-State, Seen0-Next, Seen-Rest): a state not seen before joins the next
% layer, with its plan.
keep_unseen(Reversed, Action-State, Seen0-Next, Seen-Rest) :-
    (   get_assoc(State, Seen0, _)
    ->  Seen = Seen0, Next = Rest
    ;   put_assoc(State, Seen0, seen, Seen),
        Next = [State-[Action|Reversed]|Rest]
    ).

% no_plan_reason(Task, Hypothesis, State, Reason): why no plan exists, first cause first.
no_plan_reason(_, _, State, no_tool) :-
    \+ memberchk(tool(_), State),
    !.
no_plan_reason(Task, _, State, Nothing) :-
    \+ pending_in(Task, State, _, _),
    !,
    task_nothing_to_do(Task, Nothing).
no_plan_reason(Task, Hypothesis, State, Reason) :-
    setof(Tool, meets_conditions(Task, Hypothesis, State, Tool), Tools),
    !,
    (   memberchk(gripping(_, _), State) ; member(Tool, Tools), memberchk(graspable(Tool), State)
    ->  max_plan_length(Max),
        Reason = no_plan_within(Max)
    ;   Reason = not_graspable(Tools)
    ).
no_plan_reason(_, _, _, no_tool_satisfies(tool_pose)).

% pending_in(Task, State, Cube, Place): what holds while Task is still to do holds in State, for Cube and
% Place.
pending_in(Task, State, Cube, Place) :-
    task_pending(Task, Cube, Place, Pending),
    members(Pending, State).

members([], _).
members([Literal|Literals], State) :-
    member(Literal, State),
    members(Literals, State).

% meets_conditions(Task, Hypothesis, State, Tool): Tool's handle and a hook of it, with a cube and a place
% where the task is still to do, meet the conditions of the tool-pose hypothesis in State.
meets_conditions(Task, Hypothesis, State, Tool) :-
    pending_in(Task, State, Cube, Place),
    member(handle(Tool, Handle), State),
    member(hook(Tool, Hook), State),
    tool_pose_split(Hypothesis, Handle, Hook, Cube, Place, Conditions, _),
    split_state(State, Static, Fluents),
    satisfied(Conditions, Static, Fluents).

%!  planned_effects(+Task, +Hypothesis, +State, +Actions, -Effects) is det.
%   Effects lists, for each action of the plan Actions of Task executed from State, its ground add effects:
%   what the planner expects to observe once the action is done.
planned_effects(Task, Hypothesis, State0, Actions, Effects) :-
    sort(State0, State),
    split_state(State, Static, Fluents),
    foldl(planned_effect(Task-Hypothesis, Static), Actions, Effects, Fluents, _).

% planned_effect(Task-Hypothesis, Static, Action, Added, Fluents, Next): Action applies, adding Added.
planned_effect(Model, Static, Action, Added, Fluents, Next) :-
    (   transition(Model, Static, Fluents, Action, Added, Next)
    ->  true
    ;   domain_error(applicable_action, Action)
    ).
