"""GravityCompensation: the joint torques that hold Baxter against gravity, fed forward to its actuators."""

from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import BasicVector, LeafSystem


class GravityCompensation(LeafSystem):
    """Feeds forward the torques that hold Baxter's joints against gravity at the measured configuration."""

    def __init__(self, plant: MultibodyPlant, baxter):
        super().__init__()
        self._plant = plant
        self._plant_context = plant.CreateDefaultContext()
        self._state = self.DeclareVectorInputPort("plant_state", plant.num_multibody_states())
        self._dofs = [plant.get_joint_actuator(i).joint().velocity_start()
                      for i in plant.GetJointActuatorIndices(baxter)]
        self.DeclareVectorOutputPort("actuation", len(self._dofs), self._calc)

    def _calc(self, context, output: BasicVector) -> None:
        self._plant.SetPositionsAndVelocities(self._plant_context, self._state.Eval(context))
        tau_g = self._plant.CalcGravityGeneralizedForces(self._plant_context)
        output.SetFromVector(-tau_g[self._dofs])
