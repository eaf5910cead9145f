"""Task caching for the nightly stages: a stage reruns only when its code or its inputs changed.

Stage tasks take paths, hashes and small values, never DataFrames. A path argument that names a
file is keyed by the file's content, so an upstream output rewritten at the same path (a new
plan.add.xml, new routes) invalidates every stage that read it. "Its code" is the product's
whole source, not only the task's body: a task is a thin call into `forecasting/`, `planner/`
or `pipeline/`, and an upgraded forecaster must not hand back last version's forecast.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, fields, is_dataclass
from pathlib import Path
from typing import Any

from prefect.cache_policies import TASK_SOURCE, CachePolicy
from prefect.utilities.hashing import hash_objects

from pipeline.runfolder import sha256_file

PACKAGES = ("pipeline", "forecasting", "planner", "flows", "reports")


_ROOT = Path(__file__).resolve().parents[1]


def source_version(root: Path = _ROOT) -> str:
    """sha256 over every Python source of the product's packages, in path order."""
    h = hashlib.sha256()
    for pkg in PACKAGES:
        for f in sorted((root / pkg).rglob("*.py")):
            h.update(str(f.relative_to(root)).encode())
            h.update(f.read_bytes())
    return h.hexdigest()


CODE_VERSION = source_version()


def _keyed(value: Any) -> Any:
    """A file path becomes (path, content hash), a policy its identity (model, weights' hash,
    sampling), a job's dataclass and a sequence of paths what each of their fields names; anything
    else is keyed as it is."""
    if callable(getattr(value, "identity", None)) and callable(getattr(value, "decide", None)):
        return {"policy": value.identity()}
    if is_dataclass(value) and not isinstance(value, type):
        # a screening trial's programs are rewritten at one path: what a job runs is their content
        return {"__job__": type(value).__qualname__,
                **{f.name: _keyed(getattr(value, f.name)) for f in fields(value)}}
    if isinstance(value, (list, tuple)):
        return [_keyed(v) for v in value]
    if isinstance(value, (str, Path)) and str(value) and len(str(value)) < 4096:
        p = Path(value)
        try:
            if p.is_file():
                return {"file": str(p), "sha256": sha256_file(p)}
        except OSError:
            pass
    if isinstance(value, Path):
        return str(value)
    return value


@dataclass
class FileContentInputs(CachePolicy):
    """Like Prefect's INPUTS, with files named by an argument keyed by what they contain."""

    def compute_key(self, task_ctx: Any, inputs: dict[str, Any], flow_parameters: dict[str, Any],
                    **kwargs: Any) -> str | None:
        if not inputs:
            return None
        return hash_objects({"__code__": CODE_VERSION, **{k: _keyed(v) for k, v in sorted(inputs.items())}},
                            raise_on_failure=True)


STAGE_CACHE = TASK_SOURCE + FileContentInputs()
