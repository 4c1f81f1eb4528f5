"""What symbol perception reports: concepts with their properties (thesis 6, 7.6)."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Mapping
from typing import Any


@dataclasses.dataclass(frozen=True, order=True)
class PerceivedConcept:
    """One concept of the symbolic representation."""

    type: str
    colour: str
    location: str
    distance: str

    @property
    def symbol(self) -> str:
        """``distance-location-colour-type``, as the dataset's ground truth labels."""
        return f"{self.distance}-{self.location}-{self.colour}-{self.type}"

    def properties(self) -> dict[str, str]:
        return {"colour": self.colour, "location": self.location, "distance": self.distance}


def concepts_of(truth: Any) -> list[PerceivedConcept]:
    """The concepts of a ground truth: an object with ``.concepts`` (rs_exp's GroundTruth),
    or an iterable of objects or mappings with type, colour, location and distance."""
    items: Iterable[Any] = getattr(truth, "concepts", truth)
    concepts = []
    for item in items:
        get = item.get if isinstance(item, Mapping) else lambda k, i=item: getattr(i, k)
        concepts.append(
            PerceivedConcept(
                *(
                    str(getattr(get(k), "value", get(k)))
                    for k in ("type", "colour", "location", "distance")
                )
            )
        )
    return concepts


def label_of(concepts: Iterable[PerceivedConcept]) -> str:
    """Sorted symbols joined by spaces, or ``nothing``: `rs_exp`'s ground-truth label."""
    return " ".join(sorted(c.symbol for c in concepts)) or "nothing"
