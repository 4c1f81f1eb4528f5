"""Pictures of one situation (figure 7.4) and the render time, from the command line.

    python -m en_sim.snapshot --out /tmp/sim_frames --entrance south \\
        person:blue:middle:nearby ball:red:left:nearby box:yellow:right:distant

Each concept is `type:colour:location:distance`, placed at its figure 3.5 position without
noise. Writes `<prefix>_colour.png` (the top camera), `<prefix>_top.png`, `<prefix>_side.png`
and `<prefix>_depth.png`, and prints the median render time of the top camera.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from rs_util.cli import ArgumentParser, entry_point, non_negative_int

from .config import load_config
from .layout import Entrance
from .simulator import Simulator
from .types import (
    ArenaMode,
    Colour,
    Distance,
    Location,
    ObjectType,
    Pose2D,
    Scene,
    SceneObject,
    parse_enum,
)
from .views import save_png


def concept_scene(
    sim: Simulator, specs: Sequence[str], entrance: Entrance, mode: ArenaMode
) -> Scene:
    """The scene of `type:colour:location:distance` specs at their nominal positions."""
    stand = sim.layout.stand_pose(entrance) if mode is ArenaMode.ARENA else Pose2D(0.0, 0.0)
    objects = []
    for spec in specs:
        parts = spec.split(":")
        if len(parts) != 4:
            raise ValueError(f"concept {spec!r} is not type:colour:location:distance")
        kind, colour, location, distance = parts
        pose = sim.layout.concept_position(
            parse_enum(Location, location), parse_enum(Distance, distance), stand
        )
        objects.append(
            SceneObject(
                parse_enum(ObjectType, kind), parse_enum(Colour, colour), pose.x, pose.y, pose.yaw
            )
        )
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
    parser.add_argument("concepts", nargs="*", help="type:colour:location:distance")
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
