"""`rosrun rs_exp save_frames`: figure 7.4's pictures of one failure situation as PNGs.

(a) the robot's colour view, (b) a top view and (d) a side view of dataset situation
`--situation` in front of `--entrance`, with RITA at the situation's noisy stand pose.
ROS-free (no master needed); a running `rita_sim` saves the live scene with its
`~save_frames` service instead.
"""

from __future__ import annotations

import time
from pathlib import Path

from en_sim import Entrance, Simulator, load_config, scene_from_situation
from rs_exp.situations import build_situations
from rs_util.cli import ArgumentParser, entry_point, non_negative_int


def save_situation(
    out: Path, index: int, entrance: Entrance, shadows: bool = True
) -> dict[str, Path]:
    situations = build_situations()
    if not 0 <= index < len(situations):
        raise ValueError(f"--situation must be in 0..{len(situations) - 1}, not {index}")
    config = load_config(overrides={"camera.shadows": shadows})
    with Simulator(config, seed=index) as sim:
        sim.build(scene_from_situation(situations[index], sim.layout, entrance), seed=index)
        return sim.save_frames(out, f"situation_{index:04d}_{entrance.name.lower()}")


@entry_point("save_frames")
def main(argv: list[str] | None = None) -> int:
    parser = ArgumentParser(prog="save_frames", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/frames"))
    parser.add_argument(
        "--situation", type=non_negative_int, default=0, help="index of rs_exp.situations"
    )
    parser.add_argument("--entrance", choices=[e.name.lower() for e in Entrance], default="south")
    parser.add_argument("--no-shadows", action="store_true")
    args, _ros_args = parser.parse_known_args(argv)  # rosrun/roslaunch append __name:= etc.
    if args.situation >= len(build_situations()):
        parser.error(f"--situation: {args.situation} is not below {len(build_situations())}")
    began = time.perf_counter()
    paths = save_situation(
        args.out, args.situation, Entrance[args.entrance.upper()], not args.no_shadows
    )
    for view, path in paths.items():
        print(f"{view}: {path}")
    print(f"saved in {time.perf_counter() - began:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
