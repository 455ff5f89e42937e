"""Speed measurements behind `tooluse bench`. Figures are measured and reported, never asserted."""

import time

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder, EventStatus, LeafSystem
from pydrake.systems.sensors import ImageRgba8U

from diagrams.scenario import Scenario
from diagrams.station import MakeStation


class CameraPoller(LeafSystem):
    """Asks each camera for an image at its scenario rate, as perception does, so rendering is paid for."""

    def __init__(self, rates: dict[str, float]):
        super().__init__()
        for name, rate in rates.items():
            port = self.DeclareAbstractInputPort(name, AbstractValue.Make(ImageRgba8U()))
            self.DeclarePeriodicPublishEvent(1.0 / rate, 0.0, self._poller(port))

    @staticmethod
    def _poller(port):
        def poll(context):
            port.Eval(context)
            return EventStatus.Succeeded()
        return poll


def _station_with_cameras(scenario: Scenario, with_cameras: bool):
    builder = DiagramBuilder()
    station = builder.AddNamedSystem("station", MakeStation(scenario))
    if with_cameras:
        rates = {"wrist_camera": scenario.wrist_camera.rate, "global_camera": scenario.global_camera.rate}
        poller = builder.AddNamedSystem("camera_poller", CameraPoller(rates))
        for name in rates:
            builder.Connect(station.GetOutputPort(f"{name}.rgb_image"), poller.GetInputPort(name))
    builder.ExportInput(station.GetInputPort("right_arm.desired_state"), "right_arm.desired_state")
    builder.ExportInput(station.GetInputPort("gripper.position_command"), "gripper.position_command")
    return builder.Build()


def bench_station(scenario: Scenario, duration: float) -> dict:
    """Real-time factor of `duration` simulated seconds of the station holding its posture, with both cameras
    rendered at their rates and without cameras."""
    rows = {}
    for name, with_cameras in (("with_cameras", True), ("without_cameras", False)):
        diagram = _station_with_cameras(scenario, with_cameras)
        simulator = Simulator(diagram)
        context = simulator.get_mutable_context()
        diagram.GetInputPort("right_arm.desired_state").FixValue(
            context, np.concatenate([scenario.right_arm_posture, np.zeros(7)]))
        diagram.GetInputPort("gripper.position_command").FixValue(context, [scenario.gripper_opening])
        simulator.Initialize()
        start = time.perf_counter()
        simulator.AdvanceTo(duration)
        wall = time.perf_counter() - start
        rows[name] = {"simulated_s": duration, "wall_s": wall, "real_time_factor": duration / wall}
    return rows
