"""The one SWI-Prolog engine of the process, and the passage of values between Python and Prolog.

pyswip embeds a single SWI-Prolog engine per process, so this module owns it: `engine()` returns the
process-wide `PrologEngine`. Values cross as terms built through SWI-Prolog's foreign interface, never
as Prolog source text: a Python `str` becomes an atom, an `int` an integer, a `float` a float, a list
or tuple a Prolog list, a `Term` a compound term (an atom if it has no arguments) and a `Var` a
variable, shared by name within one call. Going back, atoms and strings become `str`, numbers `int`
or `float`, lists `list`, compounds `Term`, unbound variables `Var`.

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

from systems.messages import Term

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
class Var:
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
_PL_new_term_ref = _c("PL_new_term_ref", _term_t)
_PL_new_term_refs = _c("PL_new_term_refs", _term_t, _int)
_PL_new_atom = _c("PL_new_atom", _atom_t, ctypes.c_char_p)
_PL_unregister_atom = _c("PL_unregister_atom", None, _atom_t)
_PL_new_functor_sz = _c("PL_new_functor_sz", _functor_t, _atom_t, _size)
_PL_put_variable = _c("PL_put_variable", _int, _term_t)
_PL_put_term = _c("PL_put_term", _int, _term_t, _term_t)
_PL_put_chars = _c("PL_put_chars", _int, _term_t, _int, _size, ctypes.c_char_p)
_PL_put_int64 = _c("PL_put_int64", _int, _term_t, ctypes.c_int64)
_PL_put_float = _c("PL_put_float", _int, _term_t, ctypes.c_double)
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


class _Writer:
    """Puts Python values into term references, sharing named variables within one call."""

    def __init__(self):
        self.variables: dict[str, int] = {}

    def put(self, ref: int, value: object) -> None:
        if isinstance(value, bool) or value is None:
            raise TypeError(f"{value!r} has no Prolog form; pass an atom such as 'true' or 'none'")
        if isinstance(value, str):
            text = value.encode("utf-8")
            _ok(_PL_put_chars(ref, _PL_ATOM | _REP_UTF8, len(text), text), value)
        elif isinstance(value, int):
            if not -2**63 <= value < 2**63:
                raise OverflowError(f"integer {value} does not fit a Prolog int64")
            _ok(_PL_put_int64(ref, value), value)
        elif isinstance(value, float):
            if not math.isfinite(value):
                raise ValueError(f"{value!r} is not a finite number")
            _ok(_PL_put_float(ref, value), value)
        elif isinstance(value, list | tuple):
            self._put_list(ref, value)
        elif isinstance(value, Term):
            self._put_term(ref, value)
        elif isinstance(value, Var):
            self._put_variable(ref, value.name)
        elif isinstance(value, _Ref):
            _ok(_PL_put_term(ref, value.handle), value)
        else:
            raise TypeError(f"{value!r} of type {type(value).__name__} has no Prolog form")

    def _put_list(self, ref: int, items) -> None:
        _PL_put_nil(ref)
        for item in reversed(items):
            head = _PL_new_term_ref()
            self.put(head, item)
            _ok(_PL_cons_list(ref, head, ref), items)

    def _put_term(self, ref: int, term: Term) -> None:
        if not isinstance(term.name, str) or not term.name:
            raise TypeError(f"a Term's name must be a non-empty str, got {term.name!r}")
        if not term.args:
            self.put(ref, term.name)
            return
        args = _PL_new_term_refs(len(term.args))
        for i, arg in enumerate(term.args):
            self.put(args + i, arg)
        name = _PL_new_atom(term.name.encode("utf-8"))
        functor = _PL_new_functor_sz(name, len(term.args))
        _PL_unregister_atom(name)  # the functor keeps its name alive
        _ok(_PL_cons_functor_v(ref, functor, args), term)

    def _put_variable(self, ref: int, name: str) -> None:
        if name == "_":
            _PL_put_variable(ref)
            return
        if name not in self.variables:
            variable = _PL_new_term_ref()
            _PL_put_variable(variable)
            self.variables[name] = variable
        _ok(_PL_put_term(ref, self.variables[name]), name)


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
)
_MESSAGE_HOOK = Term(":-", (Term("message_hook", (Var("M"), "error", Var("L"))),
                            Term(":", ("prolog_engine", Term("collect_load_error", (Var("M"), Var("L")))))))


class PrologEngine:
    """The process's SWI-Prolog engine. Get it with `engine()`; do not make another."""

    def __init__(self):
        self._loaded_files: set[Path] = set()
        self._failed_files: set[Path] = set()
        if self.once("prolog_engine:current_predicate", Term("/", ("load_checked", 3))) is None:
            self._install_helpers()

    def _install_helpers(self) -> None:
        self.once("prolog_engine:dynamic", Term("/", ("load_error", 3)))
        for source in _HELPER_CLAUSES:
            clause = Var("Clause")
            self.once("prolog_engine:call", _conjunction(Term("term_string", (clause, source)),
                                                         Term("assertz", (clause,))))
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
        """Loads the project's Prolog module prolog/<name>.pl."""
        self.load(PROLOG_DIR / f"{name}.pl")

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
        frame = _PL_open_foreign_frame()
        try:
            writer = _Writer()
            refs = _PL_new_term_refs(len(args))
            for i, arg in enumerate(args):
                writer.put(refs + i, arg)
            handle = _PL_predicate(name.encode("utf-8"), len(args), module.encode("utf-8"))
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

    def _error_from_record(self, record: int) -> PrologError:
        ref = _PL_new_term_ref()
        _PL_recorded(record, ref)
        _PL_erase(record)
        text = self.once("prolog_engine:message_text", _Ref(ref), Var("Text"))["Text"]
        return PrologError(text.strip(), _read(ref))


def _conjunction(*goals: Term) -> Term:
    conjunction = goals[-1]
    for goal in reversed(goals[:-1]):
        conjunction = Term(",", (goal, conjunction))
    return conjunction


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
