"""`seawave-generate`: motion-planned SeaWave demonstrations as a LeRobotDataset.

    seawave-generate --repo_id=local/seawave_demo --root=/tmp/seawave_demo --num_episodes=4 \
        --levels='[1]' --skills='[pick]' --num_workers=1 --seed=0

Rerunning the same command after a crash or Ctrl-C continues where it stopped.
"""

from __future__ import annotations

import errno
import os
import sys

os.environ.setdefault("MUJOCO_GL", "egl")


def main(argv: list[str] | None = None) -> int:
    import draccus

    from seawave_sim.datagen.config import ConfigError, GenerateConfig

    argv = sys.argv[1:] if argv is None else argv
    try:
        cfg = draccus.parse(config_class=GenerateConfig, args=argv)
    except SystemExit as e:  # draccus already printed the parse error / help
        return int(e.code or 0)
    except Exception as e:  # noqa: BLE001  draccus raises assorted types for values it cannot decode
        print(f"seawave-generate: error: {e}", file=sys.stderr)
        return 2
    from seawave_sim.datagen.generate import generate, report
    from seawave_sim.video_decoder import announce

    try:
        cfg.validate()  # bad flags fail before anything else is said or done
        announce("seawave-generate")  # instead of torchcodec's 105-line traceback where it cannot load
        summary = generate(cfg)
    except ConfigError as e:
        print(f"seawave-generate: error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("\nseawave-generate: interrupted; finished shards are kept; rerun the same command to resume",
              file=sys.stderr)
        return 130
    except OSError as e:
        # Only a full disk is a "free space" problem; ConnectionError (e.g. a Ray cluster that does
        # not answer) and other OS errors are reported as what they are.
        advice = "free space and rerun" if e.errno in (errno.ENOSPC, errno.EDQUOT) else "fix the cause and rerun"
        kind = "write error" if e.errno in (errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES) else "error"
        print(f"seawave-generate: {kind}: {type(e).__name__}: {e}\nFinished shards and the previous output are "
              f"intact; {advice} the same command to resume.", file=sys.stderr)
        return 1
    print(report(summary))
    print(f"dataset: {cfg.root_path} (repo_id {cfg.repo_id}), {summary.get('wall_s', 0):.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
