/*  prolog_engine.pl -- the Prolog half of systems/prolog_engine.py: what the Python engine calls
    for itself, not for the project.

    - message_text/2 words an error term as Prolog would print it (a PrologError's message).
    - load_checked/3 loads a file and returns the errors printed meanwhile: SWI-Prolog prints a
      syntax error and carries on, so the engine would not otherwise know that a file is broken.
    - literal_set_text/2 brings a whole list of ground literals back to Python as one text, the
      fast way for an abstract state (Python reads it by splitting, never as Prolog source).

    Run the tests alone with:  swipl -q -g run_tests -t halt prolog/prolog_engine.plt
*/

:- module(prolog_engine,
          [ message_text/2,             % +Error, -Text
            load_checked/3,             % +File, +If, -Errors
            literal_set_text/2          % :Goal, -Text
          ]).

:- use_module(library(error), [must_be/2, type_error/2]).

:- meta_predicate literal_set_text(1, -).

%!  message_text(+Error, -Text) is det.
%
%   Text is Prolog's own wording of the error term Error, or Error written as a term when it has
%   no message.
message_text(Error, Text) :-
    catch(( '$messages':translate_message(Error, Lines, []), message_lines_text(Lines, Text) ),
          _, term_string(Error, Text)).

%   message_lines_text(+Lines, -Text): Text is the message Lines printed, without a prefix.
message_lines_text(Lines, Text) :-
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

                 /*******************************
                 *      LOADING WITH ERRORS     *
                 *******************************/

%   load_error(Message, Location, Text): an error printed while load_checked/3 runs, with where
%   the loader was (File:Line, or unknown) and its text; load_checked/3 takes them all away.
:- dynamic load_error/3.

%!  load_checked(+File, +If, -Errors) is det.
%
%   Loads File into module user (a module file into its own module) under load_files/2's if(If)
%   option; Errors are the errors printed meanwhile, each error(Message, Location, Text) as
%   load_error/3 keeps them, in the order they were printed.
load_checked(File, If, Errors) :-
    setup_call_cleanup(nb_setval(prolog_engine_collecting, true),
                       load_files(user:File, [if(If)]),
                       nb_setval(prolog_engine_collecting, false)),
    findall(error(Message, Location, Text), retract(load_error(Message, Location, Text)), Errors).

:- multifile user:message_hook/3.

%   While load_checked/3 runs, an error message is kept instead of printed; otherwise the hook
%   fails and the message is printed as usual.
user:message_hook(Message, error, Lines) :-
    collect_load_error(Message, Lines).

%   collect_load_error(+Message, +Lines): keeps an error printed while load_checked/3 runs, with
%   where the loader was.
collect_load_error(Message, Lines) :-
    nb_current(prolog_engine_collecting, true),
    (   source_location(File, Line)
    ->  Location = File:Line
    ;   Location = unknown
    ),
    message_lines_text(Lines, Text),
    assertz(load_error(Message, Location, Text)).

                 /*******************************
                 *        LITERALS AS TEXT      *
                 *******************************/

%!  literal_set_text(:Goal, -Text) is semidet.
%
%   call(Goal, Literals) gives a list of literals, atoms or compounds whose arguments are atoms; in
%   Text each literal is its name and arguments, each argument after a unit separator (U+1F), and
%   the literal ends with a record separator (U+1E). Fails when Goal fails; a literal of another
%   form is a type error, literal_of_atoms.
literal_set_text(Goal, Text) :-
    call(Goal, Literals),
    must_be(list, Literals),
    literal_texts(Literals, Parts),
    atomics_to_string(Parts, Text).

%   literal_texts(+Literals, -Parts): Parts are the texts of Literals, each ended by U+1E.
literal_texts([], []).
literal_texts([Literal|Literals], Parts) :-
    (   atom(Literal)
    ->  Parts = [Literal, '\x1e\'|Rest]
    ;   compound(Literal),
        compound_name_arguments(Literal, Name, Args)
    ->  Parts = [Name|ArgParts],
        argument_texts(Args, Literal, ArgParts, ['\x1e\'|Rest])
    ;   type_error(literal_of_atoms, Literal)
    ),
    literal_texts(Literals, Rest).

%   argument_texts(+Args, +Literal, -Parts, ?Tail): Parts, ending in Tail, are the atoms Args of
%   Literal, each after U+1F.
argument_texts([], _, Tail, Tail).
argument_texts([Arg|Args], Literal, ['\x1f\', Arg|Parts], Tail) :-
    (   atom(Arg)
    ->  true
    ;   type_error(literal_of_atoms, Literal)
    ),
    argument_texts(Args, Literal, Parts, Tail).
