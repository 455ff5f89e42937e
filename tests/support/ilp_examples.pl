/*  ilp_examples.pl -- the hand-written trials that the plunit tests of the ILP core share
    (prolog/version_space.plt, subsumption.plt, hg_search.plt).

    The examples are trials in the world's vocabulary (docs/conventions.md): a cube in a tube,
    against its left or right wall, and tool_N with handle tool_N_handle and hooks tool_N_hook_I.
    Attribute values are given kinds (left-value(side), back-value(end)) so that generalised
    variables read Side and End.
*/

:- module(ilp_examples,
          [ tool_parts/5,               % +N, +I, -Tool, -Handle, -Hook
            trial/3,                    % +N, +Options, -Example
            trial_types/4,              % +Tool, +Handle, +Hook, -Types
            demo/1,                     % -Example
            demo_hs/1,                  % -Hs
            side_hs/1,                  % -Hs
            hs_literal/3,               % +Hs, +N, -L
            irredundant/3,              % +Hs, +Hg, +Negatives
            rejects_all/3               % +Hs, +Hg, +Negatives
          ]).

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(pairs)).
:- use_module('../../prolog/version_space', [initial_hs/2, lgg/3, hg_clause/3]).
:- use_module('../../prolog/subsumption', [covers/2]).

%   tool_parts(+N, +I, -Tool, -Handle, -Hook): tool_N's ids, with its hook number I.
tool_parts(N, I, Tool, Handle, Hook) :-
    format(atom(Tool), 'tool_~w', [N]),
    format(atom(Handle), 'tool_~w_handle', [N]),
    format(atom(Hook), 'tool_~w_hook_~w', [N, I]).

%   trial(+N, +Options, -Example): the example of a trial with tool_N: the literals true before
%   the tool action. Options (defaults): cube_side(left), hook(1), hook_side(left),
%   hook_end(back), narrow(true) (the hook is narrower than the handle), touching(true) (the
%   hook touches the cube's back), depth(none) (shallow or deep: the cube's in_tube_depth, which
%   the trial leaves out with none).
trial(N, Options, clause(tool_pose(Handle, Hook, cube, tube), Body, Types)) :-
    option(hook(I), Options, 1),
    tool_parts(N, I, Tool, Handle, Hook),
    option(cube_side(CubeSide), Options, left),
    option(hook_side(HookSide), Options, left),
    option(hook_end(HookEnd), Options, back),
    option(narrow(Narrow), Options, true),
    option(touching(Touching), Options, true),
    option(depth(Depth), Options, none),
    (   Depth == none -> Deep = false ; Deep = true ),
    Candidates = [ true-in_tube(cube, tube),
                   true-in_tube_side(cube, tube, CubeSide),
                   true-attached_end(Handle, Hook, HookEnd),
                   true-attached_side(Handle, Hook, HookSide),
                   Narrow-narrower(Hook, Handle),
                   true-longer(Handle, tube),
                   Touching-touching(Hook, cube, back),
                   true-in_free_space(Handle, tube),
                   true-gripping(Tool),
                   Deep-in_tube_depth(cube, tube, Depth)
                 ],
    include(kept, Candidates, Held),
    pairs_values(Held, Body),
    trial_types(Tool, Handle, Hook, Types).

%   kept(+Flag-Literal): the literal is part of the trial.
kept(true-_).

%   trial_types(+Tool, +Handle, +Hook, -Types): the typing of a trial's objects and attributes.
trial_types(Tool, Handle, Hook,
            [ Handle-handle, Hook-hook, cube-cube, tube-tube, Tool-tool,
              left-value(side), right-value(side),
              back-value(end), front-value(end), middle-value(end),
              shallow-value(depth), deep-value(depth)
            ]).

%   demo(-Example): the teacher's demonstration: tool_1, cube and hook on the left.
demo(Example) :-
    trial(1, [], Example).

%   demo_hs(-Hs): h_s after the demonstration.
demo_hs(Hs) :-
    demo(Demo),
    initial_hs(Demo, Hs).

%   side_hs(-Hs): h_s after the demonstration and a success with the cube and hook on the right.
side_hs(Hs) :-
    demo(Demo),
    trial(2, [cube_side(right), hook_side(right)], Right),
    lgg(Demo, Right, Hs).

%   hs_literal(+Hs, +N, -L): L is the N-th literal of Hs's body (the same term).
hs_literal(clause(_, Body, _), N, L) :-
    nth1(N, Body, L).

%   irredundant(+Hs, +Hg, +Negatives): dropping any literal of Hg lets one of the Negatives in.
irredundant(Hs, Hg, Negatives) :-
    forall(select(_, Hg, Smaller),
           ( hg_clause(Hs, Smaller, C),
             member(N, Negatives),
             covers(C, N)
           )).

%   rejects_all(+Hs, +Hg, +Negatives): h_g covers none of the Negatives.
rejects_all(Hs, Hg, Negatives) :-
    hg_clause(Hs, Hg, C),
    forall(member(N, Negatives), \+ covers(C, N)).
