"""Where the experimenter puts the cube (Algorithm 2's generate_experiment), the world a seed learns in, and what
the robot expects to see with the cube at each place.

A configuration is a Place of the cube. In the tube task: against the left or right wall of the tube, `depth`
metres from the mouth to its front face. Each seed has a shallow and a deep place (CONFIGURATION_DEPTHS); after a
success the cube goes against the other wall, from a shallow place to the deep one and back. In the reach task:
the wall against the cube's left or right side, the cube `depth` beyond the zone's far edge, the layout's (the
task has no literal of the depth); after a success the wall goes to the cube's other side. The learner is offered
every place at once, the current one first, each as the abstract state the robot expects there (imagined_record).
"""

import dataclasses as dc
from typing import NamedTuple

import numpy as np

from diagrams.experiments.randomize import with_cube, workable_scenario
from diagrams.experiments.reach import ArmReach, layout_record, tool_object
from diagrams.experiments.version_space import Use
from diagrams.scenario import Scenario
from systems.messages import OTHER_SIDE, SIDES, Pose2, PrimitiveStates, Term, grasp_id, hook_id

# Where the experimenter can put the cube (metres from the mouth to its front face): a shallow place and a deep
# one (its centre in the tube's back half), each drawn from the seed within these ranges, against either wall.
CONFIGURATION_DEPTHS = {"shallow": (0.04, 0.09), "deep": (0.11, 0.125)}


class Place(NamedTuple):
    side: str
    depth: float

    def term(self) -> Term:
        """The ground term naming the place for the learner (prolog/learner.pl's Config)."""
        return Term("config", (self.side, self.depth))

    @classmethod
    def of_term(cls, term: Term) -> "Place":
        return cls(*term.args)

    def to_json(self) -> dict:
        return {"side": self.side, "depth": self.depth}

    @classmethod
    def from_json(cls, data: dict) -> "Place":
        return cls(data["side"], data["depth"])


def configuration_depths(seed: int) -> dict[str, float]:
    """The seed's shallow and deep places for the cube (see CONFIGURATION_DEPTHS)."""
    rng = np.random.default_rng([seed, 1])
    return {name: round(float(rng.uniform(*bounds)), 3) for name, bounds in CONFIGURATION_DEPTHS.items()}


def next_configuration(task: str, seed: int, place: Place) -> Place:
    """Where the experimenter puts the cube after a success at `place`: in the tube task against the other wall,
    at the seed's deep place if it was shallow and its shallow place if it was deep; in the reach task the wall at
    the cube's other side."""
    if task == "reach":
        return Place(OTHER_SIDE[place.side], place.depth)
    depths = configuration_depths(seed)
    deep = place.depth >= CONFIGURATION_DEPTHS["deep"][0]
    return Place(OTHER_SIDE[place.side], depths["shallow" if deep else "deep"])


def configurations(task: str, seed: int, current: Place) -> list[Place]:
    """The cube's places the experimenter can set up, the current one first: in the tube task against either wall,
    at the seed's shallow and deep places; in the reach task the wall at either side of the cube, where it is."""
    depths = [current.depth] if task == "reach" else configuration_depths(seed).values()
    return [current] + [Place(side, depth) for side in SIDES for depth in depths if (side, depth) != current]


def learning_layout(scenario: Scenario, seed: int) -> Scenario:
    """The world a seed learns in: seed 0 is the scenario as written (the paper's experiment); any other seed
    draws the whole layout, turned (the tube's, the tools' places and yaws, and so perception's ids and order), one
    the right arm can work in with the cube at every place of the seed's configurations, with the cube at the
    seed's shallow place. The teacher sets up its own demonstration: the cube against the wall its tool's hook is
    on when the hand holds the tool by the end away from the hook (the hook's side in the tool's own frame; the
    seed's draw when its tool has hooks on both sides), its tool lying at any yaw, where the arm can take it by
    that end and take the cube out with it (ArmReach's way, planned as the controllers plan it). In the reach task
    the cube stays where the layout has it, the wall on the side the teacher's hook is on."""
    if seed == 0:
        return scenario
    teacher = scenario.teacher_tool
    sides = ({hook.side for hook in tool_object(teacher, scenario.shapes[teacher], Pose2(0.0, 0.0)).hooks}
             if teacher else set())

    def demonstration_side(layout: Scenario) -> str:
        return next(iter(sides)) if len(sides) == 1 else layout.cube.side

    if scenario.task == "reach":
        layout = workable_scenario(scenario, seed)
        return with_cube(layout, demonstration_side(layout), layout.cube.depth)
    shallow = configuration_depths(seed)["shallow"]
    reach = ArmReach(scenario)

    def teacher_can(layout: Scenario) -> bool:
        if not teacher:
            return True
        record = layout_record(with_cube(layout, demonstration_side(layout), shallow))
        handle = grasp_id(teacher, 1)
        return any(reach.way(record, Use(teacher, handle, hook_id(teacher, k))).possible
                   for k in range(1, len(record.by_id(teacher).hooks) + 1))

    layout = workable_scenario(scenario, seed, reach, accept=teacher_can, cubes=lambda layout: configurations(
        scenario.task, seed, Place(demonstration_side(layout), shallow)))
    return with_cube(layout, demonstration_side(layout), shallow)


def imagined_record(task: str, record: PrimitiveStates, place: Place) -> PrimitiveStates:
    """What the robot expects to see with the cube at `place`: the record with its cube moved there, in the tube as
    perception measured it; in the reach task, the cube on the zone's axis `depth` beyond its far edge and the wall
    against its `side`, its far end flush with the cube's far face (docs/conventions.md), as perception measured
    them."""
    if task == "reach":
        return _imagined_reach(record, place)
    tube, cube = record.by_id("tube"), record.by_id("cube")
    size = cube.extent.width_x
    free = tube.free_space
    y = free.y_max - size / 2 if place.side == "left" else free.y_min + size / 2
    x, y = tube.pose.apply((place.depth + size / 2, y))
    moved = dc.replace(cube, pose=Pose2(float(x), float(y), tube.pose.yaw))
    return dc.replace(record, objects=tuple(moved if o.id == "cube" else o for o in record.objects))


def _imagined_reach(record: PrimitiveStates, place: Place) -> PrimitiveStates:
    zone, cube, wall = record.by_id("zone"), record.by_id("cube"), record.by_id("wall")
    size = cube.extent.width_x
    x = zone.extent.x_max + place.depth + size / 2  # the cube's centre, in the zone's frame
    across = (size + wall.extent.width_y) / 2 * (1.0 if place.side == "left" else -1.0)
    moved = {"cube": dc.replace(cube, pose=zone.pose.compose(Pose2(x, 0.0))),
             "wall": dc.replace(wall, pose=zone.pose.compose(Pose2(x + (size - wall.extent.width_x) / 2, across)))}
    return dc.replace(record, objects=tuple(moved.get(o.id, o) for o in record.objects))
