"""The conversions beside the messages, imported as the nodes import them (devel space)."""

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from std_msgs.msg import Header

from rs_msgs.camera import camera_info_msg, image_msg
from rs_msgs.concepts import concept_msg, concept_of, concepts_of, representation_msg
from rs_msgs.msg import ConceptProperty, Heard, SymbolicRepresentation
from rs_util.concepts import Concept, VocabularyError

BALL = Concept("ball", "red", "left", "nearby")
PERSON = Concept("person", "blue")


def test_a_scene_goes_out_as_a_representation_and_comes_back_as_the_same_concepts():
    message = representation_msg([BALL, PERSON], Header(frame_id="entrance"))
    assert isinstance(message, SymbolicRepresentation)
    assert message.sentence == "There is a red ball nearby on the left and a blue person."
    assert concepts_of(message) == [BALL, PERSON]
    assert [(p.kind, p.value) for p in message.concepts[1].properties] == [("colour", "blue")]
    assert message.concepts[0].pose.orientation.w == 1.0 and message.concepts[0].confidence == 1


def test_perceived_concepts_carry_their_centroid_and_confidence():
    message = representation_msg(
        [BALL], Header(), "seen", positions=[(1, 0.5, 0.2)], confidences=[0.7]
    )
    (concept,) = message.concepts
    assert (concept.pose.position.x, concept.pose.position.y, concept.pose.orientation.w) == (
        1.0,
        0.5,
        1.0,
    )
    assert concept.confidence == pytest.approx(0.7) and message.sentence == "seen"


def test_a_property_of_no_facet_is_refused_or_told_and_skipped():
    message = concept_msg(BALL)
    message.properties.append(ConceptProperty("shine", "glossy"))
    with pytest.raises(VocabularyError, match="kind 'shine'"):
        concept_of(message)
    told = []
    assert concept_of(message, told.append) == BALL and told == ["shine"]


def test_what_was_heard_carries_its_concepts_the_same_way():
    heard = Heard(meaning="scene", concepts=[concept_msg(PERSON)])
    assert concepts_of(heard) == [PERSON]


def test_an_image_keeps_its_bytes_and_a_camera_info_its_calibration():
    depth = np.array([[1000, 0], [250, 4000]], dtype="<u2")
    message = image_msg(depth, "16UC1", Header(frame_id="cam"))
    assert (message.height, message.width, message.step, message.encoding) == (2, 2, 4, "16UC1")
    assert np.array_equal(np.frombuffer(message.data, "<u2").reshape(2, 2), depth)
    rgb = np.zeros((2, 3, 3), np.uint8)
    assert image_msg(rgb, "rgb8", Header()).step == 9

    class Info:
        width, height, distortion_model = 640, 480, "plumb_bob"
        D, K, R, P = (0,) * 5, (570.3, 0, 319.5, 0, 570.3, 239.5, 0, 0, 1), (1,) * 9, (0,) * 12

    info = camera_info_msg(Info, Header(frame_id="cam"))
    assert info.K[0] == 570.3 and info.header.frame_id == "cam" and info.width == 640


def test_a_process_that_finds_the_sources_first_still_imports_the_generated_messages():
    # A spawned worker inherits catkin's sys.path, which puts rs_msgs/src in front.
    sources = str(Path(__file__).resolve().parents[1] / "src")
    path = os.pathsep.join([sources, os.environ.get("PYTHONPATH", "")])
    code = "import rs_msgs.concepts, rs_msgs.msg; print(rs_msgs.msg.SymbolicRepresentation._type)"
    done = subprocess.run(
        [sys.executable, "-c", code],
        env={**os.environ, "PYTHONPATH": path},
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.stdout.strip() == "rs_msgs/SymbolicRepresentation", done.stderr
