"""The non-symbolic features of the dataset's snapshots, as the experiments read them."""

import numpy as np
import pytest

from rs_behavior_recovery.non_symbolic.features import FeatureConfig, FeatureSet, snapshot_features
from rs_exp import situation_features
from rs_exp.dataset import Dataset
from rs_exp.dataset.generate import GenerationOptions, generate


@pytest.fixture(scope="module")
def subset(tmp_path_factory):
    out = tmp_path_factory.mktemp("dataset")
    generate(GenerationOptions(out, jobs=1, failure_limit=4, training_limit=0, per_bag=4))
    return out


def test_a_worker_describes_a_sample_as_the_recoverer_does(subset):
    situation_features._open(str(subset))
    with Dataset.open(subset) as dataset:
        position = dataset.failures()[1]
        sample = dataset.sample(position)
        index, vector = situation_features._features(position)
    assert index == sample.entry.index
    assert np.array_equal(vector, snapshot_features(sample.rgb, sample.depth))
    assert vector.shape == (450,) and np.isfinite(vector).all()


def test_the_hue_depth_set_is_described_by_the_same_worker(subset):
    situation_features._open(str(subset), situation_features.HUE_DEPTH)
    with Dataset.open(subset) as dataset:
        position = dataset.failures()[0]
        sample = dataset.sample(position)
        _, vector = situation_features._features(position)
    expected = snapshot_features(sample.rgb, sample.depth, FeatureConfig(FeatureSet.HUE_DEPTH))
    assert np.array_equal(vector, expected) and vector.shape == (40,)


def test_a_dataset_without_every_situation_is_refused_by_name(subset, tmp_path):
    with pytest.raises(ValueError, match=str(subset)):
        situation_features.ensure(subset, tmp_path / "features.npy", jobs=1, progress=False)
    assert not (tmp_path / "features.npy").exists()
