/*  prolog_engine.plt -- plunit tests of prolog_engine.pl, the Prolog half of the Python engine.

    Run alone with:  swipl -q -g run_tests -t halt prolog/prolog_engine.plt
*/

:- use_module(prolog_engine).
:- use_module(library(plunit)).
:- use_module(library(lists)).

%   written_file(+Name, +Text, -File): File is a fresh temporary file Name.pl holding Text.
written_file(Name, Text, File) :-
    tmp_file(Name, Base),
    file_name_extension(Base, pl, File),
    setup_call_cleanup(open(File, write, Out), write(Out, Text), close(Out)).

:- begin_tests(message_text).

test(an_error_in_prologs_words) :-
    catch(atom_length(_, _), Error, true),
    message_text(Error, Text),
    assertion(sub_string(Text, _, _, _, "not sufficiently instantiated")).

test(a_term_without_a_message_is_named) :-
    message_text(no_such_message(1), Text),
    assertion(sub_string(Text, _, _, _, "no_such_message(1)")).

:- end_tests(message_text).

%   SWI-Prolog 9 warns that a directive whose error was kept, not printed, failed: that warning is
%   not the test's output.
:- multifile user:message_hook/3.
user:message_hook(goal_failed(directive, user:atom_length(_, _)), warning, _).

:- begin_tests(load_checked).

test(a_clean_file_has_no_errors, Errors == []) :-
    written_file(clean, "clean_fact(1).\n", File),
    load_checked(File, true, Errors),
    assertion(user:clean_fact(1)),
    delete_file(File).

test(a_syntax_error_with_its_line) :-
    written_file(broken, "ok(1).\nbroken(X :- .\nok(2).\n", File),
    load_checked(File, true, Errors),
    delete_file(File),
    assertion(Errors = [error(_, _, _)]),
    Errors = [error(Message, _, Text)],
    assertion(Message = error(syntax_error(_), file(File, 2, _, _))),
    assertion(sub_string(Text, _, _, _, "Syntax error")),
    assertion(user:ok(2)).

test(an_error_in_a_directive_where_the_loader_was) :-
    written_file(directive, "directive_fact(1).\n:- atom_length(_, _).\n", File),
    load_checked(File, true, [error(_, Location, _)]),
    delete_file(File),
    assertion(Location == File:2).

test(errors_are_kept_only_while_loading, fail) :-
    prolog_engine:collect_load_error(error(instantiation_error, _), []).

:- end_tests(load_checked).

:- begin_tests(literal_set_text).

test(literals_as_separated_fields,
     Text == "in_tube\x1f\cube\x1f\tube\x1e\gripper_empty\x1e\") :-
    literal_set_text(=([in_tube(cube, tube), gripper_empty]), Text).

test(no_literals_no_text, Text == "") :-
    literal_set_text(=([]), Text).

test(a_goal_that_fails, fail) :-
    literal_set_text(lists:nth0(5, [a]), _).

test(arguments_must_be_atoms, error(type_error(literal_of_atoms, at(cube, 0.5)))) :-
    literal_set_text(=([at(cube, 0.5)]), _).

test(a_list_is_expected, error(type_error(list, not_a_list))) :-
    literal_set_text(=(not_a_list), _).

:- end_tests(literal_set_text).
