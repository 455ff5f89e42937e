"""CameraPoller: asks cameras for images at fixed rates, as a consumer that reads every frame would; what the
bench uses to measure what rendering costs."""

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import EventStatus, LeafSystem
from pydrake.systems.sensors import ImageRgba8U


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
