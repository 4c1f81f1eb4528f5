"""Pictures of one situation (figure 7.4) and the render time, from the command line.

    python -m en_sim.snapshot --out /tmp/sim_frames --entrance south \\
        nearby-middle-blue-person nearby-left-red-ball distant-right-yellow-box

Each concept is its label or observation string (`rs_util.concepts.Concept.from_text`:
``nearby-middle-blue-person``, ``nearby-blue-middle-person``), with a colour, a location and
a distance, placed at its figure 3.5 position without noise. Writes `<prefix>_colour.png`
(the top camera), `<prefix>_top.png`, `<prefix>_side.png` and `<prefix>_depth.png`, and
prints the median render time of the top camera.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rs_util.cli import ArgumentParser, entry_point, non_negative_int
from rs_util.concepts import Concept, Distance, Facet, Location, word_of

from .config import load_config
from .layout import Entrance
from .simulator import Simulator
from .types import ArenaMode, Pose2D, Scene, SceneObject
from .views import save_png


def concept_scene(
    sim: Simulator, labels: Sequence[str], entrance: Entrance, mode: ArenaMode
) -> Scene:
    """The scene of concepts given by their labels (or observation strings) at their
    nominal positions; each needs its location and distance (`VocabularyError` if not)."""
    stand = sim.layout.stand_pose(entrance) if mode is ArenaMode.ARENA else Pose2D(0.0, 0.0)
    objects = []
    for label in labels:
        concept = Concept.from_text(label)
        location = Location(word_of(Facet.LOCATION, concept.location))  # it needs one
        distance = Distance(word_of(Facet.DISTANCE, concept.distance))
        pose = sim.layout.concept_position(location, distance, stand)
        objects.append(SceneObject(concept, pose))
    return Scene(tuple(objects), stand, mode)


def render_seconds(sim: Simulator, frames: int) -> float:
    """Median wall-clock time of one top camera frame (colour, depth and labels)."""
    sim.render()  # the first frame also converts the models for the renderer
    times = []
    for _ in range(frames):
        start = time.perf_counter()
        sim.render()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def depth_picture(depth: np.ndarray, max_depth: float) -> np.ndarray:
    """Depth as grey levels, near is bright, no return is black."""
    grey = np.where(np.isnan(depth), 0.0, 1.0 - np.nan_to_num(depth) / max_depth * 0.8)
    return np.repeat((np.clip(grey, 0.0, 1.0) * 255).astype(np.uint8)[:, :, None], 3, axis=2)


@entry_point("sim_snapshot")
def main(argv: Sequence[str] | None = None) -> int:
    parser = ArgumentParser(prog="sim_snapshot", description=__doc__.split("\n\n")[0])
    parser.add_argument(
        "concepts", nargs="*", help="labels such as nearby-middle-blue-person (or observations)"
    )
    parser.add_argument("--out", type=Path, default=Path("/tmp/sim_frames"))
    parser.add_argument("--prefix", default="situation")
    parser.add_argument("--entrance", default="south", choices=[e.name.lower() for e in Entrance])
    parser.add_argument("--empty", action="store_true", help="the empty training place")
    parser.add_argument("--config", type=Path, help="a YAML file of simulator settings")
    parser.add_argument("--seed", type=non_negative_int, default=0)
    parser.add_argument(
        "--frames", type=non_negative_int, default=20, help="frames to time (0: none)"
    )
    args = parser.parse_args(argv)

    mode = ArenaMode.EMPTY if args.empty else ArenaMode.ARENA
    with Simulator(load_config(args.config), seed=args.seed) as sim:
        sim.build(concept_scene(sim, args.concepts, Entrance[args.entrance.upper()], mode))
        sim.run(0.2)  # let everything settle on the floor
        paths = sim.save_frames(args.out, args.prefix)
        frame = sim.render()
        paths["depth"] = save_png(
            args.out / f"{args.prefix}_depth.png",
            depth_picture(frame.depth, sim.config.camera.max_depth),
        )
        for kind, path in paths.items():
            print(f"{kind}: {path}")
        if args.frames > 0:
            seconds = render_seconds(sim, args.frames)
            size = f"{frame.info.width}x{frame.info.height}"
            print(f"render: {seconds * 1000:.0f} ms per {size} frame (median of {args.frames})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
