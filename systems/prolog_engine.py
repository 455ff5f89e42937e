"""The one SWI-Prolog engine of the process, and the passage of values between Python and Prolog.

pyswip embeds a single SWI-Prolog engine per process, so this module owns it: `engine()` returns the
process-wide `PrologEngine`. Values cross as terms built through SWI-Prolog's foreign interface, never
as Prolog source text: a Python `str` becomes an atom, an `int` an integer, a `float` a float, a list
or tuple a Prolog list, a `Term` a compound term (an atom if it has no arguments) and a `Var` a
variable, shared by name within one call. Going back, atoms and strings become `str`, numbers `int`
or `float`, lists `list`, compounds `Term`, unbound variables `Var`.

`literals` brings a whole list of ground literals back as one text of separated fields, not term by term: the
fast way for an abstract state (the text is data, read by splitting it, never as Prolog source).

A Prolog exception becomes a `PrologError` carrying Prolog's own message and the error term. Loading a
file collects the errors SWI-Prolog prints (it only prints syntax errors, then carries on) and raises
them as a `PrologLoadError` naming the file and the line.
"""

from __future__ import annotations

import ctypes
import importlib.resources
import math
from dataclasses import dataclass
from pathlib import Path

from pyswip import core as _swi  # importing pyswip starts the process's SWI-Prolog engine

from systems.messages import Immutable, Term

PROLOG_DIR = Path(importlib.resources.files("tooluse.prolog"))  # prolog/, installed as package data


class PrologError(RuntimeError):
    """A Prolog exception: `message` is Prolog's own text for it, `term` the error term."""

    def __init__(self, message: str, term: object = None):
        super().__init__(message)
        self.message = message
        self.term = term


class PrologLoadError(PrologError):
    """A Prolog file that did not load cleanly: `path` and `line` locate the first error."""

    def __init__(self, path: str, line: int | None, message: str, term: object = None):
        where = f"{path}:{line}" if line is not None else path
        # a syntax error's text already starts with file:line:column
        super().__init__(message if message.startswith(f"{path}:") else f"{where}: {message}", term)
        self.path = path
        self.line = line


@dataclass(frozen=True)
class Var(Immutable):
    """A Prolog variable; the same name is the same variable within one call ("_" is always fresh)."""

    name: str


# --- SWI-Prolog's foreign interface (SWI-Prolog.h), declared here so that pyswip's own prototypes
# --- are left as they are.
_term_t = ctypes.c_size_t
_atom_t = ctypes.c_size_t
_functor_t = ctypes.c_size_t
_fid_t = ctypes.c_size_t
_pointer = ctypes.c_void_p


def _c(name: str, restype, *argtypes):
    return ctypes.CFUNCTYPE(restype, *argtypes)((name, _swi._lib))


_int = ctypes.c_int
_size = ctypes.c_size_t
_PL_open_foreign_frame = _c("PL_open_foreign_frame", _fid_t)
_PL_discard_foreign_frame = _c("PL_discard_foreign_frame", None, _fid_t)
_PL_mark_string_buffers = _c("PL_mark_string_buffers", None, ctypes.POINTER(ctypes.c_size_t))
_PL_release_string_buffers_from_mark = _c("PL_release_string_buffers_from_mark", None, ctypes.c_size_t)
_PL_new_term_ref = _c("PL_new_term_ref", _term_t)
_PL_new_term_refs = _c("PL_new_term_refs", _term_t, _int)
_PL_new_atom = _c("PL_new_atom", _atom_t, ctypes.c_char_p)
_PL_unregister_atom = _c("PL_unregister_atom", None, _atom_t)
_PL_new_functor_sz = _c("PL_new_functor_sz", _functor_t, _atom_t, _size)
_PL_put_variable = _c("PL_put_variable", _int, _term_t)
_PL_put_term = _c("PL_put_term", _int, _term_t, _term_t)
_PL_put_chars = _c("PL_put_chars", _int, _term_t, _int, _size, ctypes.c_char_p)
_PL_put_nil = _c("PL_put_nil", _int, _term_t)
_PL_cons_list = _c("PL_cons_list", _int, _term_t, _term_t, _term_t)
_PL_cons_functor_v = _c("PL_cons_functor_v", _int, _term_t, _functor_t, _term_t)
_PL_term_type = _c("PL_term_type", _int, _term_t)
_PL_get_nchars = _c("PL_get_nchars", _int, _term_t, ctypes.POINTER(_size), ctypes.POINTER(_pointer),
                    ctypes.c_uint)
_PL_free = _c("PL_free", None, _pointer)
_PL_get_int64 = _c("PL_get_int64", _int, _term_t, ctypes.POINTER(ctypes.c_int64))
_PL_get_float = _c("PL_get_float", _int, _term_t, ctypes.POINTER(ctypes.c_double))
_PL_get_name_arity_sz = _c("PL_get_name_arity_sz", _int, _term_t, ctypes.POINTER(_atom_t),
                           ctypes.POINTER(_size))
_PL_get_arg_sz = _c("PL_get_arg_sz", _int, _size, _term_t, _term_t)
_PL_get_list = _c("PL_get_list", _int, _term_t, _term_t, _term_t)
_PL_put_atom = _c("PL_put_atom", _int, _term_t, _atom_t)
_PL_get_atom = _c("PL_get_atom", _int, _term_t, ctypes.POINTER(_atom_t))
_PL_register_atom = _c("PL_register_atom", None, _atom_t)
_PL_predicate = _c("PL_predicate", _pointer, ctypes.c_char_p, _int, ctypes.c_char_p)
_PL_open_query = _c("PL_open_query", _pointer, _pointer, _int, _pointer, _term_t)
_PL_next_solution = _c("PL_next_solution", _int, _pointer)
_PL_cut_query = _c("PL_cut_query", _int, _pointer)
_PL_exception = _c("PL_exception", _term_t, _pointer)
_PL_record = _c("PL_record", _pointer, _term_t)
_PL_recorded = _c("PL_recorded", _int, _pointer, _term_t)
_PL_erase = _c("PL_erase", None, _pointer)
_PL_thread_self = _c("PL_thread_self", _int)
_PL_thread_attach_engine = _c("PL_thread_attach_engine", _int, _pointer)

_PL_VARIABLE, _PL_ATOM, _PL_INTEGER, _PL_FLOAT, _PL_STRING, _PL_TERM, _PL_NIL, _PL_LIST_PAIR = (
    1, 2, 3, 5, 6, 7, 8, 10)
_CVT_ATOM, _CVT_STRING, _CVT_VARIABLE, _BUF_MALLOC, _REP_UTF8 = 0x1, 0x2, 0x40, 0x20000, 0x100000
_PL_Q_NODEBUG, _PL_Q_CATCH_EXCEPTION = 0x04, 0x08


@dataclass(frozen=True)
class _Ref:
    """A term already in Prolog, by its handle (used to pass a caught error term back in)."""

    handle: int


# PL_unify_term() builds a whole term from one flat specification: a type tag, then its data (SWI-Prolog.h).
_PL_unify_term = _swi._lib["PL_unify_term"]  # a variadic function: no argtypes, each argument a ctypes value
_PL_unify_term.restype = _int
_double = ctypes.c_double
_T_VARIABLE, _T_FLOAT, _T_TERM, _T_ATOM, _T_FUNCTOR, _T_LIST, _T_INT64, _T_NUTF8_CHARS = 1, 5, 7, 2, 11, 12, 27, 28
_MAX_SPEC = 1023  # ctypes passes at most 1024 arguments, the term reference being one
_MAX_CACHED = 4096  # atoms and functors kept (registered) for reuse; more are made afresh each time


class _Writer:
    """Puts Python values into term references, sharing named variables within one call.

    A value is compiled into PL_unify_term's specification and built in one foreign call; a value whose
    specification is too long for one call is built from its elements. Atoms and functors are made once
    and kept: the vocabulary, object ids and words recur at every look."""

    atoms: dict[str, ctypes.c_size_t] = {}
    functors: dict[tuple[str, int], ctypes.c_size_t] = {}

    def __init__(self):
        self.variables: dict[str, int] = {}

    def put(self, ref: int, value: object) -> None:
        spec: list = []
        self._compile(value, spec)
        if len(spec) <= _MAX_SPEC:
            _ok(_PL_unify_term(_term_t(ref), *spec), value)
        elif isinstance(value, list | tuple):
            _PL_put_nil(ref)
            for item in reversed(value):
                head = _PL_new_term_ref()
                self.put(head, item)
                _ok(_PL_cons_list(ref, head, ref), value)
        else:
            args = _PL_new_term_refs(len(value.args))
            for i, arg in enumerate(value.args):
                self.put(args + i, arg)
            _ok(_PL_cons_functor_v(ref, self._functor(value.name, len(value.args)).value, args), value)

    def _compile(self, value: object, spec: list) -> None:
        kind = type(value)
        if kind is Term:
            if not isinstance(value.name, str) or not value.name:
                raise TypeError(f"a Term's name must be a non-empty str, got {value.name!r}")
            if not value.args:
                spec += self._atom(value.name)
                return
            args = value.args
            functor = self.functors.get((value.name, len(args))) or self._functor(value.name, len(args))
            spec += (_T_FUNCTOR, functor)
            for arg in args:  # the commonest arguments, finite floats and known atoms, are put in line
                if type(arg) is float and arg - arg == 0.0:
                    spec += (_T_FLOAT, _double(arg))
                elif type(arg) is str and arg in self.atoms:
                    spec += (_T_ATOM, self.atoms[arg])
                else:
                    self._compile(arg, spec)
        elif kind is str:
            spec += self._atom(value)
        elif kind is list or kind is tuple:
            spec += (_T_LIST, len(value))
            for item in value:
                self._compile(item, spec)
        elif kind is Var:
            if value.name == "_":
                spec.append(_T_VARIABLE)
            else:
                spec += (_T_TERM, _term_t(self._variable(value.name)))
        elif kind is _Ref:
            spec += (_T_TERM, _term_t(value.handle))
        elif isinstance(value, bool) or value is None:
            raise TypeError(f"{value!r} has no Prolog form; pass an atom such as 'true' or 'none'")
        elif isinstance(value, float):
            if not math.isfinite(value):
                raise ValueError(f"{value!r} is not a finite number")
            spec += (_T_FLOAT, ctypes.c_double(value))
        elif isinstance(value, int):
            if not -2**63 <= value < 2**63:
                raise OverflowError(f"integer {value} does not fit a Prolog int64")
            spec += (_T_INT64, ctypes.c_int64(value))
        elif isinstance(value, str):  # a subclass of str, Term, list or tuple: as its base
            self._compile(str(value), spec)
        elif isinstance(value, Term):
            self._compile(Term(value.name, value.args), spec)
        elif isinstance(value, list | tuple):
            self._compile(list(value), spec)
        else:
            raise TypeError(f"{value!r} of type {kind.__name__} has no Prolog form")

    def _atom(self, text: str) -> tuple:
        atom = self.atoms.get(text)
        if atom is not None:
            return (_T_ATOM, atom)
        data = text.encode("utf-8")
        if len(self.atoms) >= _MAX_CACHED:
            return (_T_NUTF8_CHARS, _size(len(data)), data)
        ref = _PL_new_term_ref()
        _ok(_PL_put_chars(ref, _PL_ATOM | _REP_UTF8, len(data), data), text)
        atom = _atom_t()
        _PL_get_atom(ref, ctypes.byref(atom))
        _PL_register_atom(atom)  # kept for good, so its handle stays valid in the cache
        self.atoms[text] = atom
        return (_T_ATOM, atom)

    def _functor(self, name: str, arity: int) -> ctypes.c_size_t:
        functor = self.functors.get((name, arity))
        if functor is None:
            atom = _PL_new_atom(name.encode("utf-8"))
            functor = _functor_t(_PL_new_functor_sz(atom, arity))  # the functor keeps its name alive
            _PL_unregister_atom(atom)
            if len(self.functors) < _MAX_CACHED:
                self.functors[(name, arity)] = functor
        return functor

    def _variable(self, name: str) -> int:
        if name not in self.variables:
            variable = _PL_new_term_ref()
            _PL_put_variable(variable)
            self.variables[name] = variable
        return self.variables[name]


def _ok(status: int, value: object) -> None:
    if not status:
        raise PrologError(f"SWI-Prolog could not build a term for {value!r} (out of stack?)")


def _read(ref: int) -> object:
    kind = _PL_term_type(ref)
    if kind in (_PL_ATOM, _PL_STRING):
        return _read_text(ref)
    if kind == _PL_INTEGER:
        value = ctypes.c_int64()
        if not _PL_get_int64(ref, ctypes.byref(value)):
            raise PrologError("a Prolog integer does not fit a Python int64")
        return value.value
    if kind == _PL_FLOAT:
        number = ctypes.c_double()
        _PL_get_float(ref, ctypes.byref(number))
        return number.value
    if kind == _PL_NIL:
        return []
    if kind == _PL_LIST_PAIR:
        return _read_list(ref)
    if kind == _PL_TERM:
        return _read_compound(ref)
    if kind == _PL_VARIABLE:
        return Var(_read_text(ref, _CVT_VARIABLE))
    raise PrologError(f"a Prolog term of type {kind} has no Python form")


def _read_text(ref: int, kinds: int = _CVT_ATOM | _CVT_STRING) -> str:
    length = _size()
    chars = _pointer()
    if not _PL_get_nchars(ref, ctypes.byref(length), ctypes.byref(chars), kinds | _BUF_MALLOC | _REP_UTF8):
        raise PrologError("a Prolog term could not be read as text")
    try:
        return ctypes.string_at(chars, length.value).decode("utf-8")
    finally:
        _PL_free(chars)


def _read_list(ref: int) -> list:
    items = []
    rest = _PL_new_term_ref()
    _PL_put_term(rest, ref)
    head = _PL_new_term_ref()
    while _PL_get_list(rest, head, rest):
        items.append(_read(head))
    if _PL_term_type(rest) != _PL_NIL:
        raise PrologError("a partial or improper Prolog list has no Python form")
    return items


def _read_compound(ref: int) -> Term:
    name = _atom_t()
    arity = _size()
    _PL_get_name_arity_sz(ref, ctypes.byref(name), ctypes.byref(arity))
    name_ref = _PL_new_term_ref()
    _PL_put_atom(name_ref, name)
    arg = _PL_new_term_ref()
    args = []
    for i in range(1, arity.value + 1):
        _PL_get_arg_sz(i, ref, arg)
        args.append(_read(arg))
    return Term(_read_text(name_ref), tuple(args))


# Helper predicates of module prolog_engine: fixed engine code, read once by term_string/2 (no data is
# ever written into Prolog text).
_HELPER_CLAUSES = (
    # message_text(+Error, -Text): Prolog's own wording of an error term.
    """message_text(Error, Text) :-
           catch(( '$messages':translate_message(Error, Lines, []), message_lines_text(Lines, Text) ),
                 _, term_string(Error, Text))""",
    """message_lines_text(Lines, Text) :-
           with_output_to(string(Text), print_message_lines(current_output, '', Lines))""",
    # collect_load_error(+Message, +Lines): keeps an error printed while load_checked/2 runs, with
    # where the loader was.
    """collect_load_error(Message, Lines) :-
           nb_current(prolog_engine_collecting, true),
           ( source_location(File, Line) -> Location = File:Line ; Location = unknown ),
           message_lines_text(Lines, Text),
           assertz(load_error(Message, Location, Text))""",
    # load_checked(+File, +If, -Errors): loads File under load_files/2's if(If) option; Errors are those
    # printed meanwhile.
    """load_checked(File, If, Errors) :-
           setup_call_cleanup(nb_setval(prolog_engine_collecting, true),
                              load_files(File, [if(If)]),
                              nb_setval(prolog_engine_collecting, false)),
           findall(error(Message, Location, Text), retract(load_error(Message, Location, Text)), Errors)""",
    # literal_set_text(+Goal, -Text): call(Goal, Literals) gives a list of literals whose arguments are atoms; in
    # Text each literal is its name and arguments, each argument after a unit separator (U+1F), and the literal
    # ends with a record separator (U+1E).
    """literal_set_text(Goal, Text) :-
           call(Goal, Literals),
           must_be(list, Literals),
           literal_texts(Literals, Parts),
           atomics_to_string(Parts, Text)""",
    """literal_texts([], [])""",
    """literal_texts([Literal|Literals], Parts) :-
           (   atom(Literal) -> Parts = [Literal, '\\x1e\\'|Rest]
           ;   compound(Literal), compound_name_arguments(Literal, Name, Args)
           ->  Parts = [Name|ArgParts], argument_texts(Args, Literal, ArgParts, ['\\x1e\\'|Rest])
           ;   type_error(literal_of_atoms, Literal)
           ),
           literal_texts(Literals, Rest)""",
    """argument_texts([], _, Tail, Tail)""",
    """argument_texts([Arg|Args], Literal, ['\\x1f\\', Arg|Parts], Tail) :-
           (   atom(Arg) -> true ; type_error(literal_of_atoms, Literal) ),
           argument_texts(Args, Literal, Parts, Tail)""",
)
_MESSAGE_HOOK = Term(":-", (Term("message_hook", (Var("M"), "error", Var("L"))),
                            Term(":", ("prolog_engine", Term("collect_load_error", (Var("M"), Var("L")))))))


class PrologEngine:
    """The process's SWI-Prolog engine. Get it with `engine()`; do not make another."""

    def __init__(self):
        self._loaded_files: set[Path] = set()
        self._failed_files: set[Path] = set()
        self._project_files: set[str] = set()
        if self.once("prolog_engine:current_predicate", Term("/", ("load_checked", 3))) is None:
            self._install_helpers()

    def _install_helpers(self) -> None:
        self.once("prolog_engine:dynamic", Term("/", ("load_error", 3)))
        for source in _HELPER_CLAUSES:
            clause = Var("Clause")  # left unbound by forall/2: a clause need not have a Python form
            self.once("prolog_engine:forall", Term("term_string", (clause, source)), Term("assertz", (clause,)))
        self.once("user:assertz", _MESSAGE_HOOK)

    def load(self, path: str | Path) -> None:
        """Loads the Prolog file at `path`; loading a loaded file again is a no-op (its dynamic facts
        stay). Raises PrologLoadError, after unloading the file, if SWI-Prolog reported an error (such as
        a syntax error) on the way; the next call loads it afresh."""
        file = Path(path).resolve()
        if file in self._loaded_files:
            return
        if not file.is_file():
            raise PrologLoadError(str(file), None, "no such Prolog file")
        condition = "true" if file in self._failed_files else "not_loaded"
        errors = self.once("prolog_engine:load_checked", str(file), condition, Var("Errors"))["Errors"]
        if errors:
            self.once("user:unload_file", str(file))
            self._failed_files.add(file)
            raise _load_error(str(file), errors)
        self._failed_files.discard(file)
        self._loaded_files.add(file)

    def load_project_file(self, name: str) -> None:
        """Loads the project's Prolog module prolog/<name>.pl (at once if it is loaded: systems ask at every update)."""
        if name not in self._project_files:
            self.load(PROLOG_DIR / f"{name}.pl")
            self._project_files.add(name)

    def once(self, predicate: str, *args: object) -> dict[str, object] | None:
        """The first solution of module:name(args...), as {variable name: value}, or None if it fails."""
        found = self.solutions(predicate, *args, limit=1)
        return found[0] if found else None

    def solutions(self, predicate: str, *args: object, limit: int | None = None) -> list[dict[str, object]]:
        """Every solution (up to `limit`) of module:name(args...), each as {variable name: value}."""
        module, _, name = predicate.rpartition(":")
        if not module or not name:
            raise ValueError(f"predicate must be given as 'module:name', got {predicate!r}")
        _attach_thread()
        # Reading text stacks SWI-Prolog's string buffers, which only a release frees: without it a long-lived
        # process ends in "Too many stacked strings" (after 2**20 atoms read).
        strings = ctypes.c_size_t()
        _PL_mark_string_buffers(ctypes.byref(strings))
        frame = _PL_open_foreign_frame()
        try:
            writer = _Writer()
            refs = _PL_new_term_refs(len(args))
            for i, arg in enumerate(args):
                writer.put(refs + i, arg)
            handle = _PREDICATES.get((predicate, len(args)))
            if handle is None:  # a predicate handle is for good: made once
                handle = _PREDICATES[(predicate, len(args))] = _PL_predicate(name.encode("utf-8"), len(args),
                                                                            module.encode("utf-8"))
            query = _PL_open_query(None, _PL_Q_NODEBUG | _PL_Q_CATCH_EXCEPTION, handle, refs)
            found, error = [], None
            try:
                while (limit is None or len(found) < limit) and _PL_next_solution(query):
                    found.append({n: _read(ref) for n, ref in writer.variables.items()})
                exception = _PL_exception(query)
                if exception:
                    error = _PL_record(exception)
            finally:
                _PL_cut_query(query)
            if error is not None:
                raise self._error_from_record(error)
            return found
        finally:
            _PL_discard_foreign_frame(frame)
            _PL_release_string_buffers_from_mark(strings)

    def literals(self, predicate: str, *args: object) -> tuple[Term, ...]:
        """The literals that module:name(args..., Literals) gives, a list of atoms and compounds of atoms, as a
        tuple of Terms sorted by name then arguments, without duplicates. They come back as one text, not term by
        term (see literal_set_text): the fast way for a whole abstract state. Raises PrologError if the call
        fails."""
        module, _, name = predicate.rpartition(":")
        if not module or not name:
            raise ValueError(f"predicate must be given as 'module:name', got {predicate!r}")
        found = self.once("prolog_engine:literal_set_text", Term(":", (module, Term(name, args))), Var("Text"))
        if found is None:
            raise PrologError(f"{predicate}/{len(args) + 1} failed")
        # The separators sort below every character of an atom, so the lines sort as (name, arguments) would.
        lines = found["Text"].split("\x1e")
        lines.pop()  # after the last separator
        known = _LITERALS.get
        return tuple([known(line) or _literal(line) for line in sorted(set(lines))])

    def _error_from_record(self, record: int) -> PrologError:
        ref = _PL_new_term_ref()
        _PL_recorded(record, ref)
        _PL_erase(record)
        text = self.once("prolog_engine:message_text", _Ref(ref), Var("Text"))["Text"]
        try:
            term = _read(ref)
        except PrologError:  # a term with no Python form (a partial list): the message says it all
            term = None
        return PrologError(text.strip(), term)


_LITERALS: dict[str, Term] = {}  # the Term of each literal's text, made once (literals recur at every look)
_PREDICATES: dict[tuple[str, int], int] = {}


def _literal(line: str) -> Term:
    name, *args = line.split("\x1f")
    term = Term(name, tuple(args))
    if len(_LITERALS) < _MAX_CACHED * 4:
        _LITERALS[line] = term
    return term


def _load_error(path: str, errors: list) -> PrologLoadError:
    """The first of the load errors, error(Message, Location, Text), located as exactly as it can be."""
    message, location, text = errors[0].args
    file, line = path, None
    if isinstance(message, Term) and message.name == "error" and isinstance(message.args[1], Term) \
            and message.args[1].name == "file":
        file, line = message.args[1].args[0], message.args[1].args[1]
    elif isinstance(location, Term) and location.name == ":":
        file, line = location.args
    others = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
    return PrologLoadError(file, line, text.strip() + others, message)


def _attach_thread() -> None:
    if _PL_thread_self() == -1 and _PL_thread_attach_engine(None) < 0:
        raise PrologError("could not attach a Prolog engine to this thread")


_ENGINE: PrologEngine | None = None


def engine() -> PrologEngine:
    """The process-wide Prolog engine."""
    global _ENGINE
    if _ENGINE is None:
        _ENGINE = PrologEngine()
    return _ENGINE
