"""The design page: a `tooluse design` folder (diagrams/experiments/design.py): design.json, design.png, tool.stl,
tool.yaml, outcome.json and, with --record, replay.html.

The page shows the test episode's outcome in one line, the designed tool's drawing and dimensions, its STL's size
(as trimesh reads the file), what perception measured of the tube and the cube, the constraints the tool
satisfies with the assumptions among them, where it was printed, and the episode's actions.
"""

from pathlib import Path

import trimesh

from diagrams.apps.report.pieces import (
    GRASP_ENDS,
    data_uri,
    field_value,
    fields,
    grasp_number,
    mm,
    read_json,
    seconds,
    words,
)

# design.json's lengths, all in metres.
LENGTHS = {"inner_length", "inner_width", "cube_size", "cube_depth", "handle_length", "handle_width", "thickness",
           "hook_at", "hook_length", "hook_width", "max_opening", "finger_margin", "outside", "min_width",
           "clearance", "margin"}
SHOWN = {"scene", "limits", "tool", "assumptions", "constraints", "placement_in_tube", "printed_at", "volume_m3",
         "mass_kg", "outcome", "reason"}


def lengths(values: dict) -> list[tuple[str, object]]:
    """The fields of `values`, its lengths in millimetres."""
    return [(words(k), mm(v) if k in LENGTHS else field_value(k, v)) for k, v in values.items()
            if field_value(k, v) is not None]


def context(directory: Path, design: dict) -> dict:
    outcome = read_outcome(directory)
    result = design.get("outcome") or outcome.get("result", "")
    reason = design.get("reason") or outcome.get("reason", "")
    picture = data_uri(directory / "design.png")
    mass, volume = design.get("mass_kg"), design.get("volume_m3")
    return {
        "title": " · ".join(part for part in ("Tool design", design.get("task"), design.get("scenario")) if part),
        "outcome": result, "reason": reason,
        "drawing": {"src": picture, "href": "design.png", "alt": "the designed tool and its place in the tube"}
        if picture else None,
        "tool": lengths(design.get("tool", {})),
        "material": ", ".join(text for text in (
            f"{1000 * mass:.0f} g of PLA" if isinstance(mass, int | float) else None,
            f"{1e6 * volume:.1f} cm³" if isinstance(volume, int | float) else None) if text),
        "stl": stl_size(directory / "tool.stl"),
        "scene": lengths(design.get("scene", {})),
        "limits": lengths(design.get("limits", {})),
        "constraints": [{"text": c, "met": None} if isinstance(c, str) else
                        {"text": c.get("constraint", ""), "met": c.get("met")}
                        for c in design.get("constraints", []) if isinstance(c, str | dict)],
        "assumptions": [a for a in design.get("assumptions", []) if isinstance(a, str)],
        "placement_in_tube": point(design.get("placement_in_tube")),
        "printed_at": point(design.get("printed_at")),
        "files": [name for name in ("tool.yaml", "tool.stl", "design.png", "outcome.json", "design.json")
                  if (directory / name).exists()],
        "replay": "replay.html" if (directory / "replay.html").exists() else None,
        "actions": [{"name": a.get("name", ""), "args": ", ".join(map(argument, a.get("args", []))),
                     "start": seconds(a.get("start")), "end": seconds(a.get("end"))}
                    for a in outcome.get("actions", []) if isinstance(a, dict)],
        "simulated": seconds(outcome["simulated_s"]) if outcome.get("simulated_s") is not None else None,
        "facts": fields({k: v for k, v in design.items() if k not in SHOWN and k not in ("task", "scenario")}),
    }


def argument(text: str) -> str:
    """An action's argument, a grasp with the end of the tool it holds: tool_3_grasp_1 (its front end)."""
    number = grasp_number(text)
    return f"{text} (its {GRASP_ENDS[number]} end)" if number is not None else text


def read_outcome(directory: Path) -> dict:
    return read_json(directory / "outcome.json") if (directory / "outcome.json").exists() else {}


def point(xy) -> str | None:
    if not (isinstance(xy, list | tuple) and len(xy) == 2):
        return None
    return f"x {mm(xy[0])}, y {mm(xy[1])}"


def stl_size(path: Path) -> dict | None:
    """The STL file's size on disk, its solid's extents (millimetres, as written) and its triangles."""
    if not path.is_file():
        return None
    mesh = trimesh.load(path, file_type="stl")
    x, y, z = mesh.extents
    return {"bytes": f"{path.stat().st_size / 1024:.1f} kB", "extents": f"{x:.1f} × {y:.1f} × {z:.1f} mm",
            "triangles": len(mesh.faces), "watertight": "yes" if mesh.is_watertight else "no"}
