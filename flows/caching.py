"""Task caching for the nightly stages: a stage reruns only when its code or its inputs changed.

Stage tasks take paths, hashes and small values, never DataFrames. A path argument that names a
file is keyed by the file's content, so an upstream output rewritten at the same path (a new
plan.add.xml, new routes) invalidates every stage that read it.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from prefect.cache_policies import TASK_SOURCE, CachePolicy
from prefect.utilities.hashing import hash_objects

from pipeline.runfolder import sha256_file


def _keyed(value: Any) -> Any:
    """A file path becomes (path, content hash); anything else is keyed as it is."""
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
        return hash_objects({k: _keyed(v) for k, v in sorted(inputs.items())}, raise_on_failure=True)


STAGE_CACHE = TASK_SOURCE + FileContentInputs()
