"""Result files of the experiments: Prolog terms to and from JSON, files written whole or not at all, and the
digest that identifies a scenario by its content."""

import hashlib
import os
from pathlib import Path

from systems.messages import Term
from systems.prolog_engine import Var

# Terms to and from JSON: atoms and numbers as themselves, compounds as {"f": name, "a": [args]}.

def to_json(value):
    if isinstance(value, Term):
        return {"f": value.name, "a": [to_json(a) for a in value.args]}
    if isinstance(value, list | tuple):
        return [to_json(v) for v in value]
    if isinstance(value, Var):
        raise ValueError(f"a result must be ground, found the variable {value.name}")
    return value


def from_json(value):
    if isinstance(value, dict):
        return Term(value["f"], tuple(from_json(a) for a in value["a"]))
    if isinstance(value, list):
        return [from_json(v) for v in value]
    return value


def file_digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def write_atomically(path: Path, text: str) -> None:
    """Writes the file under a temporary name, then renames it: a reader sees the old file or the new one."""
    temporary = path.with_name(path.name + ".partial")
    temporary.write_text(text)
    os.replace(temporary, path)
