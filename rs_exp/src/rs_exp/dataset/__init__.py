"""The dataset of thesis 3.8 and 7.1 (SPEC 8, 9): 2340 failure situations and 720 training
samples, rendered by `en_sim`, stored as rosbags with an index, read without a master.

- `plan`: what is rendered (seeded); `render`: one sample with the simulator (ROS-free);
- `encoding`, `messages`, `topics`, `bag_writer`: the bags; `index`: ``index.json``;
- `generate`: the parallel generator, `cli`: ``rosrun rs_exp generate_dataset``;
- `reader`: `Dataset`, `Sample`; `cloud`: the point cloud rebuilt from a sample;
- `replay`: a sample's messages for publishing (`replay_node`: the rospy part).

docs/dataset.md describes the layout, the encodings and the measurements. Importing this
package needs rosbag and the message packages, not pybullet (only `render` and `generate`'s
workers do).
"""

from .cloud import OrganisedCloud, rebuild_cloud
from .errors import CorruptBagError, DatasetError, ForeignBagError, IndexMismatchError
from .index import DatasetIndex, IndexEntry
from .plan import Place, SampleKind
from .reader import Dataset, Sample
from .truth import ConceptTruth, GroundTruth, Pose3D

__all__ = [
    "ConceptTruth",
    "CorruptBagError",
    "Dataset",
    "DatasetError",
    "DatasetIndex",
    "ForeignBagError",
    "GroundTruth",
    "IndexEntry",
    "IndexMismatchError",
    "OrganisedCloud",
    "Place",
    "Pose3D",
    "Sample",
    "SampleKind",
    "rebuild_cloud",
]
