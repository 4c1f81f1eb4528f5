"""The property kNN of 7.6.1: the k nearest training surfaces vote, brute force in numpy.

It gives what scikit-learn's ``KNeighborsClassifier(n_neighbors=k).predict_proba`` summed
over the query rows gives (uniform weights, Euclidean distance), without its per-call
validation, which cost more than the search on a frame's few surfaces.

```python
vote = NeighbourVote(k=3).fit(x, values)     # x (n, d) training rows, values (n,) labels
vote.predict(q)                              # the label most neighbours of q's rows have
```
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


class NeighbourVote:
    """k nearest neighbours of each query row, their labels counted over all rows."""

    def __init__(self, k: int = 3) -> None:
        self.k = k

    def fit(self, x: np.ndarray, values: npt.ArrayLike) -> NeighbourVote:
        x = np.asarray(x, dtype=float)
        if x.ndim != 2 or len(x) == 0:
            raise ValueError(f"training rows must be a non-empty n x d matrix, not {x.shape}")
        self.classes_, self._codes = np.unique(np.asarray(values), return_inverse=True)
        if len(self._codes) != len(x):
            raise ValueError(f"{len(x)} training rows but {len(self._codes)} values")
        self._x = x
        self._xt = np.ascontiguousarray(x.T)
        self._squared = np.einsum("ij,ij->i", x, x)
        self._k = max(1, min(self.k, len(x)))
        return self

    def counts(self, queries: np.ndarray) -> np.ndarray:
        """Per class, how many of the k neighbours of all the query rows have it."""
        q = np.asarray(queries, dtype=float).reshape(-1, self._x.shape[1])
        # |q - x|^2 without |q|^2, which does not change a row's order.
        distances = self._squared[None, :] - 2.0 * (q @ self._xt)
        if self._k < len(self._x):
            nearest = np.argpartition(distances, self._k - 1, axis=1)[:, : self._k]
        else:
            nearest = np.broadcast_to(np.arange(len(self._x)), distances.shape)
        return np.bincount(self._codes[nearest].ravel(), minlength=len(self.classes_))

    def predict(self, queries: np.ndarray) -> str:
        """The label with the most votes (of as many, the first in sorted order)."""
        return str(self.classes_[int(np.argmax(self.counts(queries)))])
