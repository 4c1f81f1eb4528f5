"""Concept messages of any words, positions of any length and value, images of any shape:
a concept, a pose or a message, or one error of the documented type, never another.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py): what a
node's callback reads from the wire (concept messages with unknown kinds, words and
repeated properties) and what it writes (scenes with positions and confidences).
"""

import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from std_msgs.msg import Header

from rs_msgs.camera import image_msg
from rs_msgs.concepts import concept_msg, concept_of, concepts_of, position_pose, representation_msg
from rs_msgs.msg import Concept as ConceptMsg
from rs_msgs.msg import ConceptProperty, SymbolicRepresentation
from rs_util.concepts import Colour, Concept, ConceptType, Distance, Location, VocabularyError

WORDS = st.one_of(
    st.sampled_from([w.value for w in (*ConceptType, *Colour, *Location, *Distance)]),
    st.sampled_from(["", " ", "BOX", "Red", "nothing", "thing", "\x00", "é", "ball ", "side"]),
    st.text(max_size=6),
)
KINDS = st.sampled_from(["colour", "location", "distance", "type", "size", "", "COLOUR", "\x00"])
MESSAGES = st.builds(
    lambda kind, props: ConceptMsg(
        type=kind, properties=[ConceptProperty(kind=k, value=v) for k, v in props]
    ),
    WORDS,
    st.lists(st.tuples(KINDS, WORDS), max_size=4),
)


@given(MESSAGES, st.booleans())
def test_any_concept_message_is_a_concept_or_one_vocabulary_error(message, skip_others):
    skipped = []
    try:
        concept = concept_of(message, skipped.append if skip_others else None)
    except VocabularyError as error:
        assert str(error) and "\n" not in str(error)
    else:
        assert isinstance(concept, Concept)
        assert concept_of(concept_msg(concept)) == concept
        assert all(kind not in ("colour", "location", "distance") for kind in skipped)


CONCEPTS = st.builds(
    Concept,
    st.sampled_from(ConceptType),
    st.none() | st.sampled_from(Colour),
    st.none() | st.sampled_from(Location),
    st.none() | st.sampled_from(Distance),
)
NUMBERS = st.floats(allow_nan=True, allow_infinity=True) | st.integers(-(2**70), 2**70)


@given(
    st.lists(CONCEPTS, max_size=4),
    st.lists(st.none() | st.lists(NUMBERS, max_size=4), max_size=5),
    st.none() | st.lists(NUMBERS, max_size=5),
)
def test_any_scene_with_positions_is_a_message_or_one_value_error(concepts, positions, confidences):
    try:
        message = representation_msg(
            concepts, Header(), positions=positions, confidences=confidences
        )
    except (ValueError, OverflowError) as error:
        assert str(error)
    else:
        assert isinstance(message, SymbolicRepresentation)
        assert concepts_of(message) == concepts


@given(st.lists(NUMBERS, max_size=5))
def test_any_position_is_a_pose_or_one_value_error(position):
    try:
        pose = position_pose(position)
    except (ValueError, OverflowError) as error:
        assert len(position) != 3 and "position" in str(error)
    else:
        assert len(position) == 3 and pose.orientation.w == 1.0
        assert all(
            math.isnan(a) and math.isnan(float(b)) or a == float(b)
            for a, b in zip(
                (pose.position.x, pose.position.y, pose.position.z), position, strict=True
            )
        )


@given(
    hnp.arrays(
        st.sampled_from([np.uint8, np.uint16, np.float32]),
        hnp.array_shapes(min_dims=2, max_dims=3, min_side=1, max_side=8),
    )
)
def test_any_image_array_is_an_image_message_whose_bytes_are_the_arrays(array):
    message = image_msg(array, "any", Header())
    assert (message.height, message.width) == array.shape[:2]
    assert message.step * message.height == len(message.data) == array.nbytes
