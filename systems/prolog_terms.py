"""The term codec of the Prolog engine (systems/prolog_engine.py): Python values put into SWI-Prolog terms and read
back, through SWI-Prolog's foreign interface, never as Prolog source text.

A Python `str` becomes an atom, an `int` an integer, a `float` a float, a list or tuple a Prolog list, a `Term` a
compound term (an atom if it has no arguments) and a `Var` a variable, shared by name within one `TermWriter`.
Going back, atoms and strings become `str`, numbers `int` or `float`, lists `list`, compounds `Term`, unbound
variables `Var`. A value with no Prolog form is a TypeError, ValueError or OverflowError naming it; a term with no
Python form is a PrologError.
"""

from __future__ import annotations

import ctypes
import math
from dataclasses import dataclass

from pyswip import core as _swi  # importing pyswip starts the process's SWI-Prolog engine

from systems.messages import Immutable, Term


class PrologError(RuntimeError):
    """A Prolog exception: `message` is Prolog's own text for it, `term` the error term."""

    def __init__(self, message: str, term: object = None):
        super().__init__(message)
        self.message = message
        self.term = term


@dataclass(frozen=True)
class Var(Immutable):
    """A Prolog variable; the same name is the same variable within one call ("_" is always fresh)."""

    name: str


# --- SWI-Prolog's foreign interface (SWI-Prolog.h), declared here so that pyswip's own prototypes
# --- are left as they are.
term_t = ctypes.c_size_t
_atom_t = ctypes.c_size_t
_functor_t = ctypes.c_size_t
_pointer = ctypes.c_void_p


def foreign(name: str, restype, *argtypes):
    """A function of SWI-Prolog's foreign interface, with its C prototype."""
    return ctypes.CFUNCTYPE(restype, *argtypes)((name, _swi._lib))


_int = ctypes.c_int
_size = ctypes.c_size_t
PL_new_term_ref = foreign("PL_new_term_ref", term_t)
PL_new_term_refs = foreign("PL_new_term_refs", term_t, _int)
_PL_new_atom = foreign("PL_new_atom", _atom_t, ctypes.c_char_p)
_PL_unregister_atom = foreign("PL_unregister_atom", None, _atom_t)
_PL_new_functor_sz = foreign("PL_new_functor_sz", _functor_t, _atom_t, _size)
_PL_put_variable = foreign("PL_put_variable", _int, term_t)
_PL_put_term = foreign("PL_put_term", _int, term_t, term_t)
_PL_put_chars = foreign("PL_put_chars", _int, term_t, _int, _size, ctypes.c_char_p)
_PL_put_nil = foreign("PL_put_nil", _int, term_t)
_PL_cons_list = foreign("PL_cons_list", _int, term_t, term_t, term_t)
_PL_cons_functor_v = foreign("PL_cons_functor_v", _int, term_t, _functor_t, term_t)
_PL_term_type = foreign("PL_term_type", _int, term_t)
_PL_get_nchars = foreign("PL_get_nchars", _int, term_t, ctypes.POINTER(_size), ctypes.POINTER(_pointer),
                         ctypes.c_uint)
_PL_free = foreign("PL_free", None, _pointer)
_PL_get_int64 = foreign("PL_get_int64", _int, term_t, ctypes.POINTER(ctypes.c_int64))
_PL_get_float = foreign("PL_get_float", _int, term_t, ctypes.POINTER(ctypes.c_double))
_PL_get_name_arity_sz = foreign("PL_get_name_arity_sz", _int, term_t, ctypes.POINTER(_atom_t),
                                ctypes.POINTER(_size))
_PL_get_arg_sz = foreign("PL_get_arg_sz", _int, _size, term_t, term_t)
_PL_get_list = foreign("PL_get_list", _int, term_t, term_t, term_t)
_PL_put_atom = foreign("PL_put_atom", _int, term_t, _atom_t)
_PL_get_atom = foreign("PL_get_atom", _int, term_t, ctypes.POINTER(_atom_t))
_PL_register_atom = foreign("PL_register_atom", None, _atom_t)

_PL_VARIABLE, _PL_ATOM, _PL_INTEGER, _PL_FLOAT, _PL_STRING, _PL_TERM, _PL_NIL, _PL_LIST_PAIR = (
    1, 2, 3, 5, 6, 7, 8, 10)
_CVT_ATOM, _CVT_STRING, _CVT_VARIABLE, _BUF_MALLOC, _REP_UTF8 = 0x1, 0x2, 0x40, 0x20000, 0x100000


@dataclass(frozen=True)
class TermRef:
    """A term already in Prolog, by its handle (used to pass a caught error term back in)."""

    handle: int


# PL_unify_term() builds a whole term from one flat specification: a type tag, then its data (SWI-Prolog.h).
_PL_unify_term = _swi._lib["PL_unify_term"]  # a variadic function: no argtypes, each argument a ctypes value
_PL_unify_term.restype = _int
_double = ctypes.c_double
_T_VARIABLE, _T_FLOAT, _T_TERM, _T_ATOM, _T_FUNCTOR, _T_LIST, _T_INT64, _T_NUTF8_CHARS = 1, 5, 7, 2, 11, 12, 27, 28
_MAX_SPEC = 1023  # ctypes passes at most 1024 arguments, the term reference being one
_MAX_CACHED = 4096  # atoms and functors kept (registered) for reuse; more are made afresh each time


class TermWriter:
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
            _ok(_PL_unify_term(term_t(ref), *spec), value)
        elif isinstance(value, list | tuple):
            _PL_put_nil(ref)
            for item in reversed(value):
                head = PL_new_term_ref()
                self.put(head, item)
                _ok(_PL_cons_list(ref, head, ref), value)
        else:
            args = PL_new_term_refs(len(value.args))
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
                spec += (_T_TERM, term_t(self._variable(value.name)))
        elif kind is TermRef:
            spec += (_T_TERM, term_t(value.handle))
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
        ref = PL_new_term_ref()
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
            variable = PL_new_term_ref()
            _PL_put_variable(variable)
            self.variables[name] = variable
        return self.variables[name]


def _ok(status: int, value: object) -> None:
    if not status:
        raise PrologError(f"SWI-Prolog could not build a term for {value!r} (out of stack?)")


def read_term(ref: int) -> object:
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
    rest = PL_new_term_ref()
    _PL_put_term(rest, ref)
    head = PL_new_term_ref()
    while _PL_get_list(rest, head, rest):
        items.append(read_term(head))
    if _PL_term_type(rest) != _PL_NIL:
        raise PrologError("a partial or improper Prolog list has no Python form")
    return items


def _read_compound(ref: int) -> Term:
    name = _atom_t()
    arity = _size()
    _PL_get_name_arity_sz(ref, ctypes.byref(name), ctypes.byref(arity))
    name_ref = PL_new_term_ref()
    _PL_put_atom(name_ref, name)
    arg = PL_new_term_ref()
    args = []
    for i in range(1, arity.value + 1):
        _PL_get_arg_sz(i, ref, arg)
        args.append(read_term(arg))
    return Term(_read_text(name_ref), tuple(args))
