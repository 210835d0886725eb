"""The `seawave-benchmark` console script: answers --help before torch and LeRobot load.

The protocol, policies and rollouts import torch and LeRobot (8-16 s on 2 cores); the options
(config.py) do not, so `--help` is parsed from them alone and `cli` is imported only to run.
"""

from __future__ import annotations

import sys

from seawave_sim.benchmark.config import BenchmarkConfig


def main(argv: list[str] | None = None) -> int:
    """The `seawave-benchmark` console script."""
    args = sys.argv[1:] if argv is None else list(argv)
    if "-h" in args or "--help" in args:
        import draccus

        try:
            draccus.parse(config_class=BenchmarkConfig, args=["--help"])
        except SystemExit as e:
            return 0 if e.code in (0, None) else 2
    from seawave_sim.benchmark.cli import main as run  # the heavy imports

    return run(argv)
