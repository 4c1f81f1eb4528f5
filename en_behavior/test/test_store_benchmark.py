"""tools/benchmark_store.py measures writes and records experience.write_ms."""

import csv
import subprocess
import sys
from pathlib import Path

TOOL = Path(__file__).resolve().parents[2] / "tools" / "benchmark_store.py"


def test_the_benchmark_prints_medians_and_sets_its_metrics_only(tmp_path):
    metrics = tmp_path / "metrics.csv"
    metrics.write_text("name,value,unit\nfig4.1.wall_s,3.50,s\n")
    run = subprocess.run(
        [
            sys.executable,
            str(TOOL),
            "--writes",
            "50",
            "--repeats",
            "2",
            "--dir",
            str(tmp_path),
            "--metrics",
            str(metrics),
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout.count("median") >= 4 and "experience.write_ms = " in run.stdout
    with metrics.open() as stream:
        rows = {row["name"]: row for row in csv.DictReader(stream)}
    assert rows["fig4.1.wall_s"]["value"] == "3.50"
    assert rows["experience.write_ms"]["unit"] == "ms"
    assert 0.0 < float(rows["experience.write_ms"]["value"]) < 100.0
    assert "experience.write_with_observation_ms" in rows
    assert [path.name for path in tmp_path.iterdir()] == ["metrics.csv"]  # cleaned up
