"""The float type local models compute in: bfloat16 only where the CPU has it natively."""

from __future__ import annotations

import pytest

from planner.policies.precision import cpu_dtype, native_bfloat16

AVX2_ONLY = "processor\t: 0\nflags\t\t: fpu sse sse2 avx avx2 fma bmi2\n"
ZEN4 = "processor\t: 0\nflags\t\t: fpu avx avx2 avx512f avx512_bf16 avx512_vnni\n"
SAPPHIRE_RAPIDS = "processor\t: 0\nflags\t\t: avx2 avx512f amx_bf16 amx_tile amx_int8\n"
GRAVITON3 = "processor\t: 0\nFeatures\t: fp asimd sve bf16 i8mm\n"
OLD_ARM = "processor\t: 0\nFeatures\t: fp asimd evtstrm crc32\n"


@pytest.mark.parametrize("text, expected", [
    (AVX2_ONLY, "float32"), (ZEN4, "bfloat16"), (SAPPHIRE_RAPIDS, "bfloat16"), (GRAVITON3, "bfloat16"),
    (OLD_ARM, "float32"),
])
def test_bfloat16_only_where_the_cpu_computes_it(tmp_path, text, expected) -> None:
    info = tmp_path / "cpuinfo"
    info.write_text(text)
    assert cpu_dtype(info) == expected
    assert native_bfloat16(info) is (expected == "bfloat16")


def test_an_unknown_cpu_runs_float32(tmp_path) -> None:
    assert cpu_dtype(tmp_path / "no-such-file") == "float32"


def test_a_flag_named_like_bf16_inside_another_word_does_not_count(tmp_path) -> None:
    info = tmp_path / "cpuinfo"
    info.write_text("flags\t\t: avx2 avx512_bf16x_future\nmodel name\t: bf16 edition\n")
    assert cpu_dtype(info) == "float32"
