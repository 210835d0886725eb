"""Forward + backward time of Surfer's CNN image encoder alone, by stage widths.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_cnn.py --channels 32,64,96,128 16,32,64,128

The CNN is most of a CPU training update of the level-1 recipe (docs/EXPERIMENTS.md, series AA):
this prices a `--policy.cnn_channels` choice before it is trained. One batch of random 96 px
frames (the CPU presets' size) through `ConvBackbone` with FiLM on (the level-1 recipe's
`film_instruction`), `sum().backward()`, timed per call; the widths are measured in turns, so
that a change in the machine's load hits all of them alike. Reported: median ms per batch and the
encoder's parameter count.
"""

import argparse
import os
import statistics
import time

import torch

from lerobot_surfer.encoders import ConvBackbone


def widths(text: str) -> tuple[int, ...]:
    try:
        out = tuple(int(c) for c in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"{text!r}: expected comma-separated channel widths, e.g. 16,32,64,128") from None
    if not out or min(out) < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: channel widths must be positive")
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--channels", type=widths, nargs="+", default=[(32, 64, 96, 128), (16, 32, 64, 128)])
    parser.add_argument("--batch", type=int, default=32)
    parser.add_argument("--image_size", type=int, default=96)
    parser.add_argument("--rounds", type=int, default=5, help="turns over all widths")
    parser.add_argument("--calls", type=int, default=4, help="timed calls per width and turn (after one warm-up)")
    args = parser.parse_args()
    torch.manual_seed(0)
    print(f"torch {torch.__version__}, {torch.get_num_threads()} threads, load average {os.getloadavg()[0]:.2f}")
    models = {ch: ConvBackbone(ch, args.image_size, position_embedding=False, film_dim=128) for ch in args.channels}
    images = torch.rand(args.batch, 3, args.image_size, args.image_size)
    condition = torch.randn(args.batch, 128)
    times: dict[tuple[int, ...], list[float]] = {ch: [] for ch in args.channels}
    for _ in range(args.rounds):
        for ch, model in models.items():
            model(images, condition).sum().backward()  # warm-up: allocator and oneDNN primitives
            for _ in range(args.calls):
                t = time.perf_counter()
                model(images, condition).sum().backward()
                times[ch].append(time.perf_counter() - t)
    print("\n| cnn_channels | parameters | forward + backward ms (median) | vs the first |")
    print("|---|---|---|---|")
    base = statistics.median(times[args.channels[0]])
    for ch, model in models.items():
        med = statistics.median(times[ch])
        n = sum(p.numel() for p in model.parameters())
        print(f"| {list(ch)} | {n / 1e3:.0f} k | {med * 1e3:.1f} | {med / base:.2f} |")


if __name__ == "__main__":
    main()
