"""Reading a scenario file: `LoadScenario` loads it with Drake's yaml_load_typed into the schema
(diagrams/scenario.py), gives it its task's scene (the tube task's fields, or the reach task's, each at its
defaults where the file leaves it out; a field of the other task is an error), resolves its tools' shapes from
their tool-set files and checks it as a whole (diagrams/scenario_checks.py). Every problem is a `ScenarioError`
naming the field and the value, before anything is built.
"""

import dataclasses as dc
import types
import typing
from pathlib import Path

from pydrake.common.yaml import yaml_load_data, yaml_load_typed

from diagrams.scenario import MODELS_DIR, PACKAGE_NAME, TASKS, Scenario, ScenarioError, ToolSet, ToolShape, Wall, Zone
from diagrams.scenario_checks import check_scenario

# The fields of each task's scene that the other task has not.
TASK_FIELDS = {"tube": ("tube",), "reach": ("zone", "wall")}


def resolve_path(uri_or_path: str, relative_to: Path) -> Path:
    """package://tooluse/... is a file of models/ (package data); anything else is a path, taken relative to
    `relative_to` (a tool set's to its scenario file) when it is relative."""
    prefix = f"package://{PACKAGE_NAME}/"
    if uri_or_path.startswith(prefix):
        return MODELS_DIR / uri_or_path[len(prefix):]
    path = Path(uri_or_path)
    return path if path.is_absolute() else relative_to / path


def LoadScenario(filename: str | Path, overrides: dict | None = None) -> Scenario:
    """Reads, resolves and checks a scenario file (a path, or package://tooluse/scenarios/...). Every problem is
    a ScenarioError naming field and value."""
    path = resolve_path(str(filename), Path())
    if not path.is_file():
        raise ScenarioError(f"scenario file {str(path)!r} does not exist")
    raw, scenario = _yaml_load(path, Scenario)
    _give_task_scene(scenario, raw, path)
    for key, value in (overrides or {}).items():
        setattr(scenario, key, value)
    scenario.shapes = _resolve_tool_shapes(scenario, path.parent)
    check_scenario(scenario)
    return scenario


def _give_task_scene(scenario: Scenario, raw: dict, path: Path) -> None:
    """The scenario's scene for its task: the other task's fields None, its own at their defaults where the file
    leaves them out. A field of the other task in the file is an error."""
    if scenario.task not in TASKS:
        raise ScenarioError(f"{path}: task must be one of {list(TASKS)}, got {scenario.task!r}")
    for task, fields in TASK_FIELDS.items():
        for field in fields:
            if task != scenario.task and field in raw:
                raise ScenarioError(f"{path}: {field} is a field of the {task} task; this scenario's task is "
                                    f"{scenario.task!r}")
    with_task_scene(scenario)


def with_task_scene(scenario: Scenario) -> Scenario:
    """The scenario with its task's scene: in the reach task no tube (the schema's default), the zone and the wall
    at their defaults where unset. (Also for a scenario read back from its YAML text, which leaves None out.)"""
    if scenario.task == "reach":
        scenario.tube = None
        scenario.zone = scenario.zone or Zone()
        scenario.wall = scenario.wall or Wall()
    return scenario


def _yaml_load(path: Path, schema):
    """Checks the raw YAML against the schema first, so that a wrong key or value is reported by its field
    path (for example `cube.depth`), then lets Drake's yaml_load_typed build the dataclass; returns the raw YAML
    and the dataclass."""
    try:
        raw = yaml_load_data(path.read_text())
    except RuntimeError as error:
        raise ScenarioError(f"{path}: not valid YAML: {str(error).splitlines()[0]}") from None
    if raw is None:
        raw = {}
    _check_yaml_value(raw, schema, "", path)
    try:
        return raw, yaml_load_typed(filename=str(path), schema=schema)
    except (RuntimeError, ValueError, TypeError, AssertionError) as error:
        raise ScenarioError(f"{path}: {str(error).strip().splitlines()[0]}") from None


def _schema_fields(schema) -> dict | None:
    if dc.is_dataclass(schema):
        return {f.name: f.type for f in dc.fields(schema)}
    if hasattr(schema, "__fields__"):  # a pydrake-bound struct such as MultibodyPlantConfig
        return {f.name: f.type for f in schema.__fields__}
    return None


def _check_yaml_value(value, schema, field: str, path: Path) -> None:
    where = field or "the top level"
    fields = _schema_fields(schema)
    if fields is not None:
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: {where} must be a mapping of fields, got {value!r}")
        for key, item in value.items():
            if key not in fields or key == "shapes":
                known = sorted(k for k in fields if k != "shapes")
                raise ScenarioError(f"{path}: unknown field {_join(field, key)!r} (known fields: {known})")
            _check_yaml_value(item, fields[key], _join(field, key), path)
        return
    origin, args = typing.get_origin(schema), typing.get_args(schema)
    if origin is types.UnionType and type(None) in args:  # an optional field: absent, null or its type
        if value is not None:
            (present,) = (a for a in args if a is not type(None))
            _check_yaml_value(value, present, field, path)
    elif origin is list:
        if not isinstance(value, list):
            raise ScenarioError(f"{path}: {where} must be a list, got {value!r}")
        for index, item in enumerate(value):
            _check_yaml_value(item, args[0], f"{field}[{index}]", path)
    elif origin is dict:
        if not isinstance(value, dict):
            raise ScenarioError(f"{path}: {where} must be a mapping, got {value!r}")
        for key, item in value.items():
            _check_yaml_value(item, args[1], _join(field, str(key)), path)
    elif schema is float and not (isinstance(value, int | float) and not isinstance(value, bool)):
        raise ScenarioError(f"{path}: {where} must be a number, got {value!r}")
    elif schema is int and not (isinstance(value, int) and not isinstance(value, bool)):
        raise ScenarioError(f"{path}: {where} must be an integer, got {value!r}")
    elif schema is bool and not isinstance(value, bool):
        raise ScenarioError(f"{path}: {where} must be true or false, got {value!r}")
    elif schema is str and not isinstance(value, str):
        raise ScenarioError(f"{path}: {where} must be a string, got {value!r}")


def _join(field: str, key: str) -> str:
    return f"{field}.{key}" if field else key


def _resolve_tool_shapes(scenario: Scenario, base: Path) -> dict[str, ToolShape]:
    library: dict[str, ToolShape] = {}
    for index, entry in enumerate(scenario.tool_sets):
        path = resolve_path(entry, base)
        if not path.is_file():
            raise ScenarioError(f"tool_sets[{index}]: file {entry!r} does not exist")
        library.update(_yaml_load(path, ToolSet)[1].tools)
    shapes = {}
    for index, placement in enumerate(scenario.tools):
        if placement.shape not in library:
            raise ScenarioError(f"tools[{index}].shape: {placement.shape!r} is not in the tool sets "
                                f"(known: {sorted(library)})")
        shapes[placement.name] = library[placement.shape]
    return shapes
