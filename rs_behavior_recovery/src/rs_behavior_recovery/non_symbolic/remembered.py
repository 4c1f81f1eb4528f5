"""A snapshot's feature vector as one stored word, so a restarted robot learns it again.

An experience store keeps an observation as text: of camera images only their sizes
(``colour:480x640x3 depth:480x640``). The non-symbolic recoverer adds one word, the
features it computed, ``<feature set>:<v1>,<v2>,...`` with every value written exactly
(the shortest text that reads back as the same double). Replaying the store hands the
recoverer the stored words; it reads its features back from that word, so a restarted
brain learns exactly the vectors the uninterrupted one learned.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.features import FeatureConfig, as_feature_vector


def features_word(features: np.ndarray, config: FeatureConfig) -> str:
    """The word ``<kind>:<v1>,<v2>,...`` of a feature vector (exact values)."""
    return f"{config.kind.value}:" + ",".join(repr(float(value)) for value in features)


def is_stored_text(observation: object) -> bool:
    """Whether ``observation`` is a stored observation's words (a sequence of strings)."""
    return (
        isinstance(observation, (tuple, list))
        and bool(observation)
        and all(isinstance(word, str) for word in observation)
    )


def features_from_words(words: Sequence[str], config: FeatureConfig) -> np.ndarray:
    """The feature vector in a stored observation's words; a clear error without one."""
    prefix = f"{config.kind.value}:"
    found = [word[len(prefix) :] for word in words if word.startswith(prefix)]
    if not found:
        text = " ".join(words)
        shown = text if len(text) <= 60 else f"{text[:40]} ... {text[-15:]}"
        raise SnapshotError(
            f"the stored observation {shown!r} holds no {config.kind.value} features (an "
            f"experience stored without them, or with another feature set) to learn from",
            "features",
        )
    try:
        values = [float(value) for value in found[-1].split(",")]
    except ValueError:
        raise SnapshotError(
            f"the stored {config.kind.value} features are not numbers", "features"
        ) from None
    return as_feature_vector(np.array(values), config)
