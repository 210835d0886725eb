"""Demonstration generation: motion-planned expert episodes -> a LeRobotDataset v3.

Pipeline: slots (one per wanted episode, level x skill round-robin) are grouped into shards; a
worker fills each shard with successful episodes (retrying a slot with fresh seeds on failure),
writes it as a small finalized LeRobotDataset and commits it with an atomic rename; committed
shards are merged with LeRobot's `aggregate_datasets` into the output dataset, each keeping its own
video and data files (packing them rewrites the growing file per shard: `pack_files`). A crash loses at
most the shards in flight, and rerunning continues from the committed ones.
"""

from seawave_sim.datagen.config import ConfigError, GenerateConfig

__all__ = ["ConfigError", "GenerateConfig"]
