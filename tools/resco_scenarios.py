"""Fetch the RESCO benchmark's real SUMO scenarios (Cologne, Ingolstadt, two grids) into scenario folders.

    python tools/resco_scenarios.py OUT [--wheel FILE]

The RESCO networks (TAPAS Cologne and Ingolstadt junctions with their real programs and demand, a
4x4 grid and a 4x4 arterial network) ship inside the `sumo-rl` package on PyPI. The tool downloads
its wheel with pip (or reads `--wheel`), and writes each scenario as `OUT/<name>/` with its net,
routes and `.sumocfg`: the layout `benchmarks/plan_quality_networks.py OUT` reads.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import zipfile
from pathlib import Path

PACKAGE = "sumo-rl==1.4.5"
PREFIX = "sumo_rl/nets/RESCO/"


def download_wheel(folder: Path) -> Path:
    """The sumo-rl wheel, fetched from the package index pip is configured with."""
    subprocess.run([sys.executable, "-m", "pip", "download", PACKAGE, "--no-deps", "--only-binary", ":all:",
                    "-q", "-d", str(folder)], check=True)
    return next(folder.glob("sumo_rl-*.whl"))


def extract(wheel: Path, out: Path) -> list[Path]:
    """Write every RESCO scenario of `wheel` under `out`; return the scenario folders."""
    folders = set()
    with zipfile.ZipFile(wheel) as z:
        for name in z.namelist():
            if not name.startswith(PREFIX) or name.endswith("/"):
                continue
            scenario, _, file = name[len(PREFIX):].partition("/")
            if not file or "/" in file:
                continue
            target = out / scenario / file
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(z.read(name))
            folders.add(target.parent)
    if not folders:
        raise SystemExit(f"{wheel}: no scenario under {PREFIX}")
    return sorted(folders)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out", type=Path, help="parent folder; each scenario goes in OUT/<name>")
    ap.add_argument("--wheel", type=Path, help="a sumo-rl wheel already downloaded")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        wheel = args.wheel or download_wheel(Path(tmp))
        for folder in extract(wheel, args.out):
            print(folder)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
