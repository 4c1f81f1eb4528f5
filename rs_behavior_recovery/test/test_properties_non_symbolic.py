"""Images and feature matrices of any shape, dtype and NaN pattern: features, or one
`SnapshotError` naming the input, never another exception.

Properties over generated inputs (Hypothesis, 1,000 examples each: see conftest.py): colour
and depth snapshots for every feature set, and feature matrices paired with situation
indices that the matrix may not have rows for (a matrix made for another dataset).
"""

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from rs_behavior_recovery.non_symbolic.errors import SnapshotError
from rs_behavior_recovery.non_symbolic.features import FeatureConfig, FeatureSet, snapshot_features
from rs_behavior_recovery.non_symbolic.situations import SituationDistances

DTYPES = st.sampled_from([np.uint8, np.uint16, np.int64, np.float32, np.float64, np.bool_])
SPECIAL_FLOATS = [np.nan, np.inf, -np.inf, 0.0, -0.0, -1.0, 1e30, 0.5, 3.0, 1e300]


@st.composite
def arrays(draw, ndim: st.SearchStrategy[int], side: int = 12):
    """A small array of any shape and dtype; float ones full of NaN, infinity and extremes."""
    dtype = draw(DTYPES)
    shape = tuple(draw(st.lists(st.integers(0, side), min_size=draw(ndim), max_size=4)))
    if len(shape) == 3 and draw(st.booleans()):
        shape = (*shape[:2], 3)  # often a plausible colour image
    if np.dtype(dtype).kind == "f":
        with np.errstate(over="ignore"):  # 1e300 is infinite in float32
            values = np.array(SPECIAL_FLOATS).astype(dtype)
        return values[draw(hnp.arrays(np.intp, shape, elements=st.integers(0, len(values) - 1)))]
    return draw(hnp.arrays(dtype, shape))


@given(arrays(st.integers(2, 3)), arrays(st.integers(1, 3)), st.sampled_from(FeatureSet))
def test_any_snapshot_is_a_feature_vector_or_one_snapshot_error(colour, depth, kind):
    config = FeatureConfig(kind=kind)
    try:
        features = snapshot_features(colour, depth, config)
    except SnapshotError as error:
        assert error.image in ("colour", "depth", "features") and "\n" not in str(error)
    else:
        assert features.shape == (config.n_features,) and np.isfinite(features).all()


@given(
    arrays(st.integers(1, 3), side=6),
    st.integers(1, 6),
    st.lists(st.integers(-3, 12), min_size=1, max_size=5),
)
def test_any_feature_matrix_and_situations_give_distances_or_one_snapshot_error(
    features, n_features, situations
):
    try:
        distances = SituationDistances(features, n_features)
        rows = distances.rows(np.array(situations))
    except SnapshotError as error:
        assert error.image in ("features", "situation_features") and "\n" not in str(error)
    else:
        assert rows.shape == (len(situations), distances.n_situations)
        assert np.isfinite(rows).all() and (rows >= 0).all()
