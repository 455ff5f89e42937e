"""The Meshcat action display: a sign per action and plan status, the one of the running action shown."""

import base64
import json

import cv2
import numpy as np
from pydrake.geometry import Meshcat, MeshcatParams
from pydrake.math import RigidTransform

from systems.action_display import (
    ACTION_COLORS,
    SIGNS,
    ActionDisplay,
    sign_gltf,
    sign_image,
    sign_key,
    sign_pose,
    sign_words,
)
from systems.messages import ActiveAction


def test_the_sign_shown_is_the_running_actions_or_else_the_plans_status():
    assert sign_key(ActiveAction(name="pull_cube", plan_status="running")) == "pull_cube"
    assert sign_key(ActiveAction(plan_status="waiting")) == "waiting"
    assert sign_key(ActiveAction(name="ungrip_tool", plan_status="complete")) == "complete"
    assert set(ACTION_COLORS) | {"waiting", "complete", "failed", "no_plan"} == set(sign_words())


def test_a_sign_is_a_quad_whose_texture_is_the_words_image():
    image = sign_image("position_tool", ACTION_COLORS["position_tool"])
    assert image.shape[0] == 64 and image.shape[1] > 4 * 64
    assert (image[0, 0] == [51, 102, 255]).all()  # the action's colour around the words
    assert (image.min(axis=(0, 1)) < 40).all()  # and the words in black
    gltf = json.loads(sign_gltf(image, height=0.1))
    texture = base64.b64decode(gltf["images"][0]["uri"].split(",", 1)[1])
    decoded = cv2.cvtColor(cv2.imdecode(np.frombuffer(texture, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
    assert (decoded == image).all()
    positions = gltf["accessors"][0]
    width = positions["max"][2] - positions["min"][2]
    assert np.isclose(positions["max"][1] - positions["min"][1], 0.1)
    assert np.isclose(width / 0.1, image.shape[1] / image.shape[0], rtol=1e-6)
    buffer = base64.b64decode(gltf["buffers"][0]["uri"].split(",", 1)[1])
    assert len(buffer) == gltf["buffers"][0]["byteLength"] == 4 * 12 + 4 * 8 + 6 * 2


def test_a_sign_faces_the_viewer():
    X_WS = sign_pose([1.0, 0.0, 0.5], [0.0, -1.0, 1.0])
    face = X_WS.rotation().matrix() @ [-1.0, 0.0, 0.0]  # the quad's face is -x of its frame
    assert np.allclose(face[:2], np.array([-1.0, -1.0]) / np.sqrt(2))


def test_the_display_sets_a_sign_for_every_action_and_status():
    """Which one shows is animated in the replay: the browser test (tests/diagrams/apps/test_report.py) sees
    the running action's sign there."""
    meshcat = Meshcat(MeshcatParams(host="localhost"))
    ActionDisplay(meshcat, table_z=-0.18, X_WSign=RigidTransform([0.8, -0.3, 0.3]))
    for key in sign_words():
        assert meshcat.HasPath(f"{SIGNS}/{key}")
