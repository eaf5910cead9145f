"""Where a stage keeps its checkpoints, the one a killed run resumes from, and the space they need."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

from pipeline.errors import UserError

KEEP = 2                       # checkpoints kept per stage (the newest; older ones are deleted)
_CKPT = re.compile(r"^checkpoint-(\d+)$")


def last_checkpoint(folder: Path) -> Path | None:
    """The newest complete `checkpoint-N` of a stage (one with its trainer state), if any."""
    folder = Path(folder)
    if not folder.is_dir():
        return None
    found = [(int(m.group(1)), p) for p in folder.iterdir()
             if (m := _CKPT.match(p.name)) and (p / "trainer_state.json").is_file()]
    return max(found)[1] if found else None


def weights_bytes(model_dir: Path) -> int:
    """Bytes of a model folder's weight files."""
    return sum(p.stat().st_size for p in Path(model_dir).glob("*.safetensors")) + \
        sum(p.stat().st_size for p in Path(model_dir).glob("*.bin"))


def needed_bytes(base: Path, stages: int) -> int:
    """Disk a run needs: per stage KEEP checkpoints of float32 weights with Adam's two moments (x3), plus
    each stage's model; a bfloat16 base is counted at float32 (training runs in float32)."""
    w = weights_bytes(base)
    fp32 = 2 * w if _is_half(base) else w
    return stages * (KEEP * 3 * fp32 + fp32)


def _is_half(base: Path) -> bool:
    cfg = Path(base) / "config.json"
    text = cfg.read_text() if cfg.is_file() else ""
    return '"bfloat16"' in text or '"float16"' in text


def check_disk(out: Path, base: Path, stages: int) -> None:
    """Refuse to start when the output's file system cannot hold the checkpoints (shutil.disk_usage)."""
    where = Path(out).resolve()
    while not where.exists():
        where = where.parent
    free = shutil.disk_usage(where).free
    need = needed_bytes(base, stages)
    if free < need:
        raise UserError(f"{out}: {free / 1e9:.1f} GB free on its disk; training needs about {need / 1e9:.1f} GB "
                        f"for checkpoints ({KEEP} per stage of weights and optimizer state); free space or "
                        "choose another --out")
