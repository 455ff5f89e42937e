/*  The tasks the robot knows, and the one door to their modules.

    A task is named by an atom, the scenario's `task` field: tube (tube_task.pl) or reach (reach_task.pl).
    Every task module exports the same predicates (tube_task.pl's module comment says what each is for);
    the rest of the abstract layer takes the task as an argument and asks it here, so that none of it names
    a task, its literals or its objects.

    A name that is no task is a domain error naming it.
*/
:- module(task, [
    task/1,
    task_goal/2,
    task_place/2,
    task_pending/4,
    task_achieved/4,
    task_undone/4,
    task_nothing_to_do/2,
    task_limits/6,
    task_constraint/5,
    task_situation/5,
    task_default_hypothesis/2
]).

:- use_module(tube_task, []).
:- use_module(reach_task, []).

% task_module(Task, Module): the module of Task.
task_module(tube, tube_task).
task_module(reach, reach_task).

%!  task(?Task) is nondet.
%   Task names a task.
task(Task) :- task_module(Task, _).

% module_of(+Task, -Module): the module of Task, or a domain error naming it.
module_of(Task, Module) :-
    must_be(atom, Task),
    (   task_module(Task, Module)
    ->  true
    ;   domain_error(task, Task)
    ).

%!  task_goal(+Task, -Goal) is det.
task_goal(Task, Goal) :- module_of(Task, M), M:goal(Goal).

%!  task_place(+Task, -Kind) is det.
task_place(Task, Kind) :- module_of(Task, M), M:place(Kind).

%!  task_pending(+Task, ?Cube, ?Place, -Literals) is det.
task_pending(Task, Cube, Place, Literals) :- module_of(Task, M), M:pending(Cube, Place, Literals).

%!  task_achieved(+Task, ?Cube, ?Place, -Literals) is det.
task_achieved(Task, Cube, Place, Literals) :- module_of(Task, M), M:achieved(Cube, Place, Literals).

%!  task_undone(+Task, ?Cube, ?Place, -Patterns) is det.
task_undone(Task, Cube, Place, Patterns) :- module_of(Task, M), M:undone(Cube, Place, Patterns).

%!  task_nothing_to_do(+Task, -Reason) is det.
task_nothing_to_do(Task, Reason) :- module_of(Task, M), M:nothing_to_do(Reason).

%!  task_limits(+Task, ?Tool, ?Handle, ?Cube, ?Place, -Limits) is det.
task_limits(Task, Tool, Handle, Cube, Place, Limits) :- module_of(Task, M), M:limits(Tool, Handle, Cube, Place, Limits).

%!  task_constraint(+Task, +Limit, +State, -Boxes, -Meaning) is semidet.
task_constraint(Task, Limit, State, Boxes, Meaning) :- module_of(Task, M), M:constraint(Limit, State, Boxes, Meaning).

%!  task_situation(+Task, ?Literal, ?CubeBox, -Boxes, -Meaning) is nondet.
task_situation(Task, Literal, CubeBox, Boxes, Meaning) :- module_of(Task, M), M:situation(Literal, CubeBox, Boxes, Meaning).

%!  task_default_hypothesis(+Task, -Clause) is det.
task_default_hypothesis(Task, Clause) :- module_of(Task, M), M:default_hypothesis(Clause).
