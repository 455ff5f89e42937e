"""The one SWI-Prolog engine of the process: queries, errors as exceptions, loading files.

pyswip embeds a single SWI-Prolog engine per process, so this module owns it: `engine()` returns the
process-wide `PrologEngine`. Values cross as terms (systems/prolog_terms.py, the codec), never as Prolog source
text; `Var` names a variable, shared by name within one call.

`literals` brings a whole list of ground literals back as one text of separated fields, not term by term: the
fast way for an abstract state (the text is data, read by splitting it, never as Prolog source).

A Prolog exception becomes a `PrologError` carrying Prolog's own message and the error term. Loading a
file collects the errors SWI-Prolog prints (it only prints syntax errors, then carries on) and raises
them as a `PrologLoadError` naming the file and the line. The Prolog the engine needs for itself (the error
texts, the checked load, the literals' text) is the module prolog/prolog_engine.pl, loaded when the engine starts.
"""

from __future__ import annotations

import ctypes
import importlib.resources
from pathlib import Path

from systems.messages import Term
from systems.prolog_terms import (
    PL_new_term_ref,
    PL_new_term_refs,
    PrologError,
    TermRef,
    TermWriter,
    Var,
    foreign,
    read_term,
    term_t,
)

__all__ = ["PROLOG_DIR", "PrologEngine", "PrologError", "PrologLoadError", "Var", "engine"]

PROLOG_DIR = Path(importlib.resources.files("tooluse.prolog"))  # prolog/, installed as package data


class PrologLoadError(PrologError):
    """A Prolog file that did not load cleanly: `path` and `line` locate the first error."""

    def __init__(self, path: str, line: int | None, message: str, term: object = None):
        where = f"{path}:{line}" if line is not None else path
        # a syntax error's text already starts with file:line:column
        super().__init__(message if message.startswith(f"{path}:") else f"{where}: {message}", term)
        self.path = path
        self.line = line


# --- The foreign interface's queries, frames and threads (SWI-Prolog.h); the terms' part is in prolog_terms.
_fid_t = ctypes.c_size_t
_pointer = ctypes.c_void_p
_int = ctypes.c_int
_PL_open_foreign_frame = foreign("PL_open_foreign_frame", _fid_t)
_PL_discard_foreign_frame = foreign("PL_discard_foreign_frame", None, _fid_t)
_PL_mark_string_buffers = foreign("PL_mark_string_buffers", None, ctypes.POINTER(ctypes.c_size_t))
_PL_release_string_buffers_from_mark = foreign("PL_release_string_buffers_from_mark", None, ctypes.c_size_t)
_PL_predicate = foreign("PL_predicate", _pointer, ctypes.c_char_p, _int, ctypes.c_char_p)
_PL_open_query = foreign("PL_open_query", _pointer, _pointer, _int, _pointer, term_t)
_PL_next_solution = foreign("PL_next_solution", _int, _pointer)
_PL_cut_query = foreign("PL_cut_query", _int, _pointer)
_PL_exception = foreign("PL_exception", term_t, _pointer)
_PL_record = foreign("PL_record", _pointer, term_t)
_PL_recorded = foreign("PL_recorded", _int, _pointer, term_t)
_PL_erase = foreign("PL_erase", None, _pointer)
_PL_thread_self = foreign("PL_thread_self", _int)
_PL_thread_attach_engine = foreign("PL_thread_attach_engine", _int, _pointer)
_PL_Q_NODEBUG, _PL_Q_CATCH_EXCEPTION = 0x04, 0x08
_MAX_LITERALS = 16384  # literal texts whose Term is kept for reuse


class PrologEngine:
    """The process's SWI-Prolog engine. Get it with `engine()`; do not make another."""

    def __init__(self):
        self._loaded_files: set[Path] = set()
        self._failed_files: set[Path] = set()
        self._project_files: set[str] = set()
        # its own module first, loaded as it is: load_checked/3, which reports a file's errors, is in it
        self.once("user:load_files", str(PROLOG_DIR / "prolog_engine.pl"),
                  [Term("if", ("not_loaded",)), Term("imports", ([],))])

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
            writer = TermWriter()
            refs = PL_new_term_refs(len(args))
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
                    found.append({n: read_term(ref) for n, ref in writer.variables.items()})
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
        term (literal_set_text/2 of prolog/prolog_engine.pl): the fast way for a whole abstract state. Raises
        PrologError if the call fails."""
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
        ref = PL_new_term_ref()
        _PL_recorded(record, ref)
        _PL_erase(record)
        text = self.once("prolog_engine:message_text", TermRef(ref), Var("Text"))["Text"]
        try:
            term = read_term(ref)
        except PrologError:  # a term with no Python form (a partial list): the message says it all
            term = None
        return PrologError(text.strip(), term)


_LITERALS: dict[str, Term] = {}  # the Term of each literal's text, made once (literals recur at every look)
_PREDICATES: dict[tuple[str, int], int] = {}


def _literal(line: str) -> Term:
    name, *args = line.split("\x1f")
    term = Term(name, tuple(args))
    if len(_LITERALS) < _MAX_LITERALS:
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
