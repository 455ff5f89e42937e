"""Shows the abstract layer in Meshcat: a sign in the scene with the name of the active action on its colour,
and the tool pose the constraint solver planned, drawn as a translucent handle. Both are recorded, so they play
back in the HTML replay too.

Colours: find_tool yellow, grip_tool orange, position_tool blue, pull_cube green, move_tool_away purple,
ungrip_tool grey; white while planning, bright green when the plan is complete, red when it failed.

Meshcat has no text, and a replay animates only transforms and properties such as `visible` (a colour track
finds no colour on the path's node), so each sign is a textured quad of its own: an embedded glTF whose texture
is a PNG of the words drawn with OpenCV, its material unlit so that the words read the same under any light. The
signs are set once and shown one at a time.
"""

import base64
import json
import math

import cv2
import numpy as np
from pydrake.common import MemoryFile
from pydrake.common.value import AbstractValue
from pydrake.geometry import Box, InMemoryMesh, Mesh, Meshcat, Rgba
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.systems.framework import EventStatus, LeafSystem

from systems.messages import ActiveAction, PrimitiveGoal

ACTION_COLORS = {
    "find_tool": Rgba(1.0, 0.85, 0.1, 1), "grip_tool": Rgba(1.0, 0.5, 0.0, 1),
    "position_tool": Rgba(0.2, 0.4, 1.0, 1), "pull_cube": Rgba(0.1, 0.7, 0.2, 1),
    "move_tool_away": Rgba(0.6, 0.2, 0.8, 1), "ungrip_tool": Rgba(0.6, 0.6, 0.6, 1),
}
STATUS_COLORS = {"waiting": Rgba(1, 1, 1, 1), "complete": Rgba(0.3, 1.0, 0.3, 1), "failed": Rgba(1, 0, 0, 1),
                 "no_plan": Rgba(1, 0, 0, 1)}
STATUS_WORDS = {"waiting": "planning", "complete": "plan complete", "failed": "plan failed", "no_plan": "no plan"}
SIGNS = "/tool_use/action_name"
PLANNED_POSE = "/tool_use/planned_tool_pose"
SIGN_HEIGHT = 0.07  # metres; the width follows from the words
SIGN_PIXELS = 64  # the texture's height


def sign_key(active: ActiveAction) -> str:
    """Which sign shows `active`: the action's name while the plan runs, else the plan's status."""
    return active.name if active.plan_status == "running" else active.plan_status


def sign_words() -> dict[str, tuple[str, Rgba]]:
    """Every sign's key, words and colour."""
    signs = {name: (name, color) for name, color in ACTION_COLORS.items()}
    signs.update({status: (STATUS_WORDS[status], color) for status, color in STATUS_COLORS.items()})
    return signs


def sign_image(words: str, color: Rgba) -> np.ndarray:
    """RGB pixels of the words in black on the colour, SIGN_PIXELS high."""
    scale, thickness = 1.3, 3
    (width, height), baseline = cv2.getTextSize(words, cv2.FONT_HERSHEY_SIMPLEX, scale, thickness)
    margin = (SIGN_PIXELS - height) // 2
    image = np.empty((SIGN_PIXELS, width + 2 * margin, 3), np.uint8)
    image[:] = [round(255 * c) for c in (color.r(), color.g(), color.b())]
    cv2.putText(image, words, (margin, SIGN_PIXELS - margin - baseline // 2), cv2.FONT_HERSHEY_SIMPLEX, scale,
                (0, 0, 0), thickness, cv2.LINE_AA)
    return image


def sign_gltf(image: np.ndarray, height: float = SIGN_HEIGHT) -> str:
    """An embedded glTF of a quad `height` high showing `image`, facing -x of its frame. glTF is y-up and
    Meshcat turns it z-up (glTF y is z, glTF z is -y), so the quad lies in glTF's y-z plane with the image's
    left-to-right along glTF +z."""
    w, h = height * image.shape[1] / image.shape[0] / 2, height / 2
    positions = np.array([[0, h, -w], [0, h, w], [0, -h, w], [0, -h, -w]], np.float32)
    uvs = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    indices = np.array([0, 1, 2, 0, 2, 3], np.uint16)
    data = positions.tobytes() + uvs.tobytes() + indices.tobytes()
    png = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))[1].tobytes()
    views = [(0, positions.nbytes), (positions.nbytes, uvs.nbytes), (positions.nbytes + uvs.nbytes, indices.nbytes)]
    return json.dumps({
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}, "metallicFactor": 0.0},
                       "doubleSided": True, "extensions": {"KHR_materials_unlit": {}}}],
        "extensionsUsed": ["KHR_materials_unlit"],
        "textures": [{"source": 0, "sampler": 0}], "samplers": [{"magFilter": 9729, "minFilter": 9729}],
        "images": [{"uri": "data:image/png;base64," + base64.b64encode(png).decode()}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteOffset": offset, "byteLength": size} for offset, size in views],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
             "min": positions.min(axis=0).tolist(), "max": positions.max(axis=0).tolist()},
            {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    })


def sign_pose(p_WS, p_WViewer) -> RigidTransform:
    """The pose of a sign at p_WS turned about z so that its face (-x of its frame) looks at the viewer."""
    dx, dy = p_WViewer[0] - p_WS[0], p_WViewer[1] - p_WS[1]
    return RigidTransform(RotationMatrix.MakeZRotation(math.atan2(-dy, -dx)), p_WS)


class ActionDisplay(LeafSystem):
    """Inputs `active_action` and `primitive_goal`; draws in `meshcat` at `rate` Hz. The sign with the action's
    name stands at `X_WSign` (see sign_pose)."""

    def __init__(self, meshcat: Meshcat, table_z: float, X_WSign: RigidTransform, rate: float = 10.0):
        super().__init__()
        self._meshcat = meshcat
        self._table_z = table_z
        self._active = self.DeclareAbstractInputPort("active_action", AbstractValue.Make(ActiveAction()))
        self._goal = self.DeclareAbstractInputPort("primitive_goal", AbstractValue.Make(PrimitiveGoal()))
        self._signs = sign_words()
        for key, (words, color) in self._signs.items():
            gltf = sign_gltf(sign_image(words, color))
            meshcat.SetObject(f"{SIGNS}/{key}", Mesh(InMemoryMesh(mesh_file=MemoryFile(gltf, ".gltf", f"{key}.gltf"))))
            meshcat.SetProperty(f"{SIGNS}/{key}", "visible", key == "waiting")
        meshcat.SetTransform(SIGNS, X_WSign)
        self.DeclarePeriodicPublishEvent(1.0 / rate, 0.0, self._publish)

    def _publish(self, context) -> EventStatus:
        t = context.get_time()
        active = self._active.Eval(context)
        shown_sign = sign_key(active)
        for key in self._signs:
            self._meshcat.SetProperty(f"{SIGNS}/{key}", "visible", key == shown_sign, t)
        goal = self._goal.Eval(context)
        shown = goal.solved and goal.tool_pose is not None and active.name == "position_tool"
        if shown:
            box, X_WT = goal.handle, goal.tool_pose
            self._meshcat.SetObject(PLANNED_POSE, Box(box.width_x, box.width_y, 0.015), Rgba(0.2, 0.4, 1.0, 0.35))
            p_WH = X_WT.apply(box.center)
            self._meshcat.SetTransform(PLANNED_POSE, RigidTransform(RotationMatrix.MakeZRotation(X_WT.yaw),
                                                                    [*p_WH, self._table_z + 0.02]), t)
        self._meshcat.SetProperty(PLANNED_POSE, "visible", bool(shown), t)
        return EventStatus.Succeeded()
