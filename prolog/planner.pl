/*  The planner: breadth-first forward search over the STRIPS models of actions.pl.

    A state is a sorted list of ground literals, the abstract state (world:abstract_state/1), with the
    type literals (tool/1, handle/2, ...) in it. Search never revisits a state, so it finds a shortest
    plan and, as the reachable states are finite, ends with an answer either way. Preconditions are
    matched against the state alone: the tool-pose conditions must hold in it for the chosen tool, the
    placement literals only become true through position_tool's effects.

    Every task ends with the gripper empty: the robot puts the tool down after using it (Table 1 ends
    with ungrip_tool), so that literal is added to the goal asked for.
*/
:- module(planner, [
    plan/3,
    planned_effects/3
]).

:- use_module(library(apply)).
:- use_module(library(assoc)).
:- use_module(library(lists)).
:- use_module(library(ordsets)).
:- use_module(actions).
:- use_module(vocabulary, [qualitative_value/1, typed_object/2]).

%!  max_plan_length(-Length) is det.
%   The longest plan searched for: a guard, well above Table 1's six actions.
max_plan_length(12).

%!  plan(+State, +Goal, -Result) is det.
%   Result is plan(Actions), a shortest sequence of ground actions that takes State to one where the
%   goal literal (or list of literals) Goal holds and the gripper is empty, or no_plan(Reason):
%       no_tool                        the state has no tool;
%       nothing_in_tube                no cube is in a tube;
%       no_tool_satisfies(tool_pose)   no tool, hook, cube and tube meet the hypothesis' conditions;
%       no_plan_within(Length)         anything else.
%   Goal must be ground and name only objects of State; otherwise an error names the literal.
plan(State0, Goal, Result) :-
    must_be(list, State0),
    goal_literals(Goal, Literals),
    sort(State0, State),
    maplist(check_goal_literal(State), Literals),
    sort([gripper_empty|Literals], TaskGoal),
    (   search(State, TaskGoal, Actions)
    ->  Result = plan(Actions)
    ;   no_plan_reason(State, Reason),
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

% transition(State, Action, Added, Next): Action's preconditions hold in State; Added are its (ground)
% add effects and Next the state it leads to: the literals matching a delete pattern removed, then the
% add effects added.
transition(State, Action, Added, Next) :-
    action(Action, Pre, Add, Delete, _),
    satisfied(Pre, State),
    must_be_ground_effects(Action, Add),
    exclude(matches_any(Delete), State, Kept),
    sort(Add, Added),
    ord_union(Kept, Added, Next).

% satisfied(Literals, State): every literal unifies with one of State, under one binding.
satisfied([], _).
satisfied([Literal|Literals], State) :-
    member(Literal, State),
    satisfied(Literals, State).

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

% search(State, Goal, Actions): breadth first, one layer of states per plan length.
search(State, Goal, Actions) :-
    list_to_assoc([State-seen], Seen),
    breadth_first([State-[]], Goal, Seen, 0, Reversed),
    reverse(Reversed, Actions).

breadth_first(Layer, Goal, _, _, Reversed) :-
    member(State-Reversed, Layer),
    ord_subset(Goal, State),
    !.
breadth_first(Layer, Goal, Seen0, Length, Reversed) :-
    Layer \== [],
    max_plan_length(Max),
    Length < Max,
    expand_layer(Layer, Seen0, Seen, Next),
    Length1 is Length + 1,
    breadth_first(Next, Goal, Seen, Length1, Reversed).

% expand_layer(Layer, Seen0, Seen, Next): Next holds every state one action away from Layer that was
% not seen before, with its reversed plan.
expand_layer([], Seen, Seen, []).
expand_layer([State-Reversed|Layer], Seen0, Seen, Next) :-
    findall(Action-Succ, transition(State, Action, _, Succ), Moves),
    foldl(keep_unseen(Reversed), Moves, Seen0-Next, Seen1-Rest),
    expand_layer(Layer, Seen1, Seen, Rest).

% keep_unseen(Reversed, Action-State, Seen0-Next, Seen-Rest): a state not seen before joins the next
% layer, with its plan.
keep_unseen(Reversed, Action-State, Seen0-Next, Seen-Rest) :-
    (   get_assoc(State, Seen0, _)
    ->  Seen = Seen0, Next = Rest
    ;   put_assoc(State, Seen0, seen, Seen),
        Next = [State-[Action|Reversed]|Rest]
    ).

% no_plan_reason(State, Reason): why no plan exists, first cause first.
no_plan_reason(State, no_tool) :-
    \+ memberchk(tool(_), State),
    !.
no_plan_reason(State, nothing_in_tube) :-
    \+ memberchk(in_tube(_, _), State),
    !.
no_plan_reason(State, no_tool_satisfies(tool_pose)) :-
    \+ tool_meets_conditions(State),
    !.
no_plan_reason(_, no_plan_within(Max)) :-
    max_plan_length(Max).

% tool_meets_conditions(State): some tool's handle and hook, with a cube in a tube, meet the
% conditions of the tool-pose hypothesis in State.
tool_meets_conditions(State) :-
    member(in_tube(Cube, Tube), State),
    member(handle(Tool, Handle), State),
    member(hook(Tool, Hook), State),
    tool_pose_split(Handle, Hook, Cube, Tube, Conditions, _),
    satisfied(Conditions, State),
    !.

%!  planned_effects(+State, +Actions, -Effects) is det.
%   Effects lists, for each action of the plan Actions executed from State, its ground add effects:
%   what the planner expects to observe once the action is done.
planned_effects(State0, Actions, Effects) :-
    sort(State0, State),
    foldl(planned_effect, Actions, Effects, State, _).

% planned_effect(Action, Added, State, Next): Action applies in State, adding Added and leading to Next.
planned_effect(Action, Added, State, Next) :-
    (   transition(State, Action, Added, Next)
    ->  true
    ;   domain_error(applicable_action, Action)
    ).
