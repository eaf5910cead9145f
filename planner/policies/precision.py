"""The float type a local model computes in on this machine's CPU.

Without native bfloat16 (AVX512-BF16 or AMX on x86, the `bf16` feature on Arm) torch and vLLM
emulate it, and generation is several times slower than in float32: on a 2-core AVX2 EPYC,
SmolLM2-135M answered 3 to 6 times faster in float32 through transformers and 3.6 times faster
through vLLM (`benchmarks/policy_throughput.py` runs each backend beside its `-bf16` form).
"""

from __future__ import annotations

from pathlib import Path

CPUINFO = Path("/proc/cpuinfo")
_NATIVE_FLAGS = {"avx512_bf16", "amx_bf16", "bf16"}


def native_bfloat16(cpuinfo: Path = CPUINFO) -> bool:
    """Whether the CPU computes bfloat16 natively (read from the kernel's CPU flags; False where unknown)."""
    if not cpuinfo.is_file():
        return False
    for line in cpuinfo.read_text(errors="replace").splitlines():
        name, _, value = line.partition(":")
        if name.strip().lower() in ("flags", "features") and _NATIVE_FLAGS & set(value.split()):
            return True
    return False


def cpu_dtype(cpuinfo: Path = CPUINFO) -> str:
    """bfloat16 where the CPU has it natively, float32 elsewhere."""
    return "bfloat16" if native_bfloat16(cpuinfo) else "float32"
