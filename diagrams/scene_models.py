"""SDFormat models of the table, the tube, the reach zone, the wall, the cube and the tools, generated from the
scenario's parameters.

Each object is one body made of boxes. The reach zone is a drawing on the table, a visual alone (nothing collides
with it: the cube slides over it). The table, the tube and the wall are rigid; the cube and the tools are compliant
hydroelastic bodies, so that flat faces rest and slide on patches, not on single points: the cube on the tube's
floor and against its walls, a tool on the tube (compliant against rigid, the cheaper hydroelastic pair), the
fingers on a handle and a hook against the cube (compliant against compliant). What moves rests on the table on
the corners of its boxes instead (`corner_points`): point contact of small spheres, which for a box on a flat
top is exact (a box meets a plane first at a corner) and costs a few contact points instead of a hydroelastic
patch of tens of polygons per box; the station keeps the boxes off the table and the corners on it only.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

from diagrams.scenario import Cube, Table, ToolShape, Tube, Wall, Zone
from diagrams.scene_geometry import tool_parts

# Contact properties: hydroelastic modulus (Pa), Hunt-Crossley dissipation (s/m), Coulomb friction.
COMPLIANT_MODULUS = 5.0e6
DISSIPATION = 5.0
FRICTION_OBJECTS = 0.4
# The corner points' sphere radius (m), inside the box, and their point-contact stiffness (N/m), and the
# table's: stiff enough that SAP treats the contact as near-rigid (objects sink well under 0.1 mm).
CORNER_RADIUS = 0.0005
POINT_STIFFNESS = 1.0e6
CORNER_TAG = "_corner"  # in the names of the corner points' collision geometries
TABLE_SIZE_Z = 0.70
ZONE_RAISE = 0.0005  # the zone's drawing is this thin a box centred on the table top: its top this far above it


@dataclass(frozen=True)
class BoxPart:
    name: str
    size: tuple[float, float, float]
    center: tuple[float, float, float]
    color: tuple[float, ...]


def _fmt(values) -> str:
    return " ".join(f"{v:.9g}" for v in values)


def _contact_xml(contact: str, friction: float) -> str:
    return (f"<drake:proximity_properties>{contact}"
            f"<drake:hunt_crossley_dissipation>{DISSIPATION:g}</drake:hunt_crossley_dissipation>"
            f"<drake:mu_dynamic>{friction:g}</drake:mu_dynamic><drake:mu_static>{friction:g}</drake:mu_static>"
            f"</drake:proximity_properties>")


def _box_xml(part: BoxPart, compliant: bool, friction: float) -> str:
    hydro = (f"<drake:compliant_hydroelastic/><drake:hydroelastic_modulus>{COMPLIANT_MODULUS:g}"
             f"</drake:hydroelastic_modulus>" if compliant else
             f"<drake:rigid_hydroelastic/><drake:point_contact_stiffness>{POINT_STIFFNESS:g}"
             f"</drake:point_contact_stiffness>")
    pose = f"<pose>{_fmt(part.center)} 0 0 0</pose>"
    geometry = f"<geometry><box><size>{_fmt(part.size)}</size></box></geometry>"
    return (f"<visual name='{part.name}_visual'>{pose}{geometry}"
            f"<material><diffuse>{_fmt(part.color)}</diffuse></material></visual>"
            f"<collision name='{part.name}'>{pose}{geometry}{_contact_xml(hydro, friction)}</collision>")


def _corners_xml(part: BoxPart, friction: float) -> str:
    """A box's eight corner points: spheres just inside its corners, touching its faces."""
    inset = [size / 2 - CORNER_RADIUS for size in part.size]
    contact = _contact_xml(f"<drake:point_contact_stiffness>{POINT_STIFFNESS:g}</drake:point_contact_stiffness>",
                           friction)
    corners = [[c + sign * d for c, sign, d in zip(part.center, signs, inset, strict=True)]
               for signs in itertools.product((-1, 1), repeat=3)]
    return "".join(f"<collision name='{part.name}{CORNER_TAG}{k}'><pose>{_fmt(p)} 0 0 0</pose>"
                   f"<geometry><sphere><radius>{CORNER_RADIUS:g}</radius></sphere></geometry>{contact}</collision>"
                   for k, p in enumerate(corners))


def _inertia_xml(mass: float, parts: list[BoxPart]) -> str:
    """Mass spread over the boxes by volume; the inertia is about the body origin's axes through the COM."""
    volumes = [p.size[0] * p.size[1] * p.size[2] for p in parts]
    total = sum(volumes)
    com = [sum(v * p.center[i] for v, p in zip(volumes, parts, strict=True)) / total for i in range(3)]
    ixx = iyy = izz = ixy = ixz = iyz = 0.0
    for v, p in zip(volumes, parts, strict=True):
        m = mass * v / total
        a, b, c = p.size
        dx, dy, dz = (p.center[i] - com[i] for i in range(3))
        ixx += m * ((b * b + c * c) / 12 + dy * dy + dz * dz)
        iyy += m * ((a * a + c * c) / 12 + dx * dx + dz * dz)
        izz += m * ((a * a + b * b) / 12 + dx * dx + dy * dy)
        ixy -= m * dx * dy
        ixz -= m * dx * dz
        iyz -= m * dy * dz
    return (f"<inertial><pose>{_fmt(com)} 0 0 0</pose><mass>{mass:.9g}</mass><inertia>"
            f"<ixx>{ixx:.9g}</ixx><ixy>{ixy:.9g}</ixy><ixz>{ixz:.9g}</ixz>"
            f"<iyy>{iyy:.9g}</iyy><iyz>{iyz:.9g}</iyz><izz>{izz:.9g}</izz></inertia></inertial>")


def _model_sdf(name: str, parts: list[BoxPart], mass: float | None, compliant: bool, friction: float,
               corner_points: bool = False) -> str:
    inertial = _inertia_xml(mass, parts) if mass is not None else ""
    boxes = "".join(_box_xml(p, compliant, friction) for p in parts)
    if corner_points:
        boxes += "".join(_corners_xml(p, friction) for p in parts)
    return (f"<?xml version='1.0'?><sdf version='1.9' xmlns:drake='http://drake.mit.edu'>"
            f"<model name='{name}'><link name='{name}'>{inertial}{boxes}</link></model></sdf>")


def table_sdf(table: Table) -> str:
    """The table slab; its body origin is at the centre of its top face."""
    size = (table.x_max - table.x_min, table.y_max - table.y_min, TABLE_SIZE_Z)
    part = BoxPart("top", size, (0.0, 0.0, -TABLE_SIZE_Z / 2), tuple(table.color))
    return _model_sdf("table", [part], None, compliant=False, friction=FRICTION_OBJECTS)


def zone_sdf(zone: Zone) -> str:
    """The reach zone as drawn on the table: a visual alone, its body origin at its centre on the table top."""
    size = (zone.length, zone.width, 2 * ZONE_RAISE)
    part = BoxPart("zone", size, (0.0, 0.0, 0.0), tuple(zone.color))
    return (f"<?xml version='1.0'?><sdf version='1.9'><model name='zone'><link name='zone'>"
            f"<visual name='zone_visual'><pose>{_fmt(part.center)} 0 0 0</pose><geometry><box><size>{_fmt(size)}"
            f"</size></box></geometry><material><diffuse>{_fmt(part.color)}</diffuse></material></visual>"
            f"</link></model></sdf>")


def wall_sdf(wall: Wall, corner_points: bool = True) -> str:
    """The wall block; its body origin is the centre of its bottom face."""
    part = BoxPart("wall", (wall.length, wall.width, wall.height), (0.0, 0.0, wall.height / 2), tuple(wall.color))
    return _model_sdf("wall", [part], wall.mass, compliant=False, friction=FRICTION_OBJECTS,
                      corner_points=corner_points)


def tube_parts(tube: Tube) -> list[BoxPart]:
    """The tube in its body frame: origin on the table at the middle of the mouth, x into the tube."""
    t, h, f = tube.wall_thickness, tube.wall_height, tube.floor_thickness
    length, width = tube.inner_length, tube.inner_width
    outer_length, outer_width = length + t, width + 2 * t
    wall, floor = tuple(tube.wall_color), tuple(tube.floor_color)
    return [
        BoxPart("floor", (outer_length, outer_width, f), (outer_length / 2, 0.0, f / 2), floor),
        BoxPart("wall_left", (outer_length, t, h), (outer_length / 2, width / 2 + t / 2, f + h / 2), wall),
        BoxPart("wall_right", (outer_length, t, h), (outer_length / 2, -width / 2 - t / 2, f + h / 2), wall),
        BoxPart("wall_back", (t, width, h), (length + t / 2, 0.0, f + h / 2), wall),
    ]


def tube_sdf(tube: Tube, corner_points: bool = True) -> str:
    return _model_sdf("tube", tube_parts(tube), tube.mass, compliant=False, friction=FRICTION_OBJECTS,
                      corner_points=corner_points)


def cube_sdf(cube: Cube) -> str:
    """The cube; its body origin is its centre."""
    part = BoxPart("cube", (cube.size,) * 3, (0.0, 0.0, 0.0), tuple(cube.color))
    return _model_sdf("cube", [part], cube.mass, compliant=True, friction=FRICTION_OBJECTS, corner_points=True)


def tool_sdf(name: str, shape: ToolShape, color: list[float]) -> str:
    """A tool; its body origin is the centre of its handle's bottom face, x along the handle."""
    thickness = shape.thickness
    parts = [BoxPart(part_name, (x1 - x0, y1 - y0, thickness), ((x0 + x1) / 2, (y0 + y1) / 2, thickness / 2),
                     tuple(color))
             for part_name, (x0, y0, x1, y1) in tool_parts(shape)]
    return _model_sdf(name, parts, shape.mass, compliant=True, friction=FRICTION_OBJECTS, corner_points=True)
