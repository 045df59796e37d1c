"""A seeded batch of episodes: serial, on a local process pool, or on a Dask cluster.

Episode ``i`` of a trial with seed ``S`` has the seed ``S * 1_000_003 + i`` whoever runs
it, and every draw of an episode comes from its own seed, so the serial run, ``workers``
processes and a Dask cluster give the same records, episode by episode; records come
back in episode order.  A crashed episode is a ``crashed`` record, never a lost batch.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field, replace

from carebook.trials.episodes import EpisodeRecord, EpisodeSpec, run_spec
from carebook.trials.faults import FaultModel


@dataclass
class Trial:
    """A batch's records and how it ran (wall time is a figure, not part of the result)."""

    scenario: str
    seed: int
    faults: str
    records: list[EpisodeRecord]
    engine: str = "serial"
    wall_s: float = 0.0
    options: dict = field(default_factory=dict)

    @property
    def episodes_per_s(self) -> float:
        return len(self.records) / self.wall_s if self.wall_s > 0 else float("nan")

    def to_json(self) -> dict:
        return {"scenario": self.scenario, "seed": self.seed, "faults": self.faults,
                "engine": self.engine, "wall_s": round(self.wall_s, 3),
                "options": self.options, "records": [r.to_json() for r in self.records]}


def episode_seed(seed: int, index: int) -> int:
    """The seed of episode ``index`` of a trial seeded ``seed``."""
    return seed * 1_000_003 + index


def specs(scenario: str, episodes: int, seed: int, faults: FaultModel, *,
          decider: str = "pomdp", recovery: bool = False, version: int | None = None,
          store: str | None = None, profile: str = "middle",
          world: str = "tasks") -> list[EpisodeSpec]:
    """The episodes of a trial, each with its own seed."""
    return [EpisodeSpec(scenario, episode_seed(seed, i), faults, decider, recovery, version,
                        store, profile, i, world) for i in range(episodes)]


def run_trial(scenario: str, episodes: int, seed: int, faults: FaultModel, *,
              decider: str = "pomdp", recovery: bool = False, version: int | None = None,
              store: str | None = None, profile: str = "middle", workers: int = 1,
              dask: str | object | None = None, progress: bool = False,
              world: str = "tasks") -> Trial:
    """Run ``episodes`` seeded episodes of ``scenario`` and return their records.

    Parameters
    ----------
    workers
        Local processes (1: in this process).
    dask
        A Dask scheduler's address (``tcp://host:8786``) or a ``distributed.Client``;
        it takes precedence over ``workers``.
    progress
        Show a tqdm progress bar.
    world
        ``ramcip``: ``tasks`` (the world of task calls, fast) or ``home`` (the real task
        layer on the pybullet home, :mod:`carebook.trials.ramcip_home`, slow).
    """
    batch = specs(scenario, episodes, seed, faults, decider=decider, recovery=recovery,
                  version=version, store=store, profile=profile, world=world)
    t = time.perf_counter()
    if dask is not None:
        records, engine = _on_dask(batch, dask, progress), f"dask {_address(dask)}"
    elif workers > 1:
        records, engine = _on_pool(batch, workers, progress), f"{workers} processes"
    else:
        records, engine = _collect(map(run_spec, batch), len(batch), progress), "serial"
    return Trial(scenario, seed, faults.name, records, engine, time.perf_counter() - t,
                 {"decider": decider, "recovery": recovery, "version": version,
                  "profile": profile, "episodes": episodes, "world": world})


def rerun(trial_specs: list[EpisodeSpec], **changes) -> list[EpisodeSpec]:
    """The same episodes with some fields changed (a paired comparison's other arm)."""
    return [replace(s, **changes) for s in trial_specs]


def _collect(results: Iterable[EpisodeRecord], total: int, progress: bool
             ) -> list[EpisodeRecord]:
    if progress:
        from tqdm import tqdm

        results = tqdm(results, total=total, unit="episode", desc="trial")
    return list(results)


def _on_pool(batch: list[EpisodeSpec], workers: int, progress: bool) -> list[EpisodeRecord]:
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(max_workers=workers) as pool:
        return _collect(pool.map(run_spec, batch, chunksize=max(1, len(batch) // (8 * workers))),
                        len(batch), progress)


def _on_dask(batch: list[EpisodeSpec], dask: str | object, progress: bool
             ) -> list[EpisodeRecord]:
    from distributed import Client

    own = isinstance(dask, str)
    client = Client(dask) if own else dask
    try:
        futures = client.map(run_spec, batch, pure=False)
        return _collect(_in_order(futures, client.gather), len(batch), progress)
    finally:
        if own:
            client.close()


def _in_order(futures: list, gather: Callable) -> Iterable[EpisodeRecord]:
    for future in futures:
        yield gather(future)


def _address(dask: str | object) -> str:
    return dask if isinstance(dask, str) else getattr(getattr(dask, "scheduler", None),
                                                      "address", "client")
