"""The base model a district trains from, checked before any work, and the model folder a stage writes."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from pipeline.errors import UserError
from planner.policies.llm import offline_hub


def check_base(base: Path) -> str:
    """The base's architecture name when it is a local HF folder of a causal LM; a UserError otherwise."""
    base = Path(base)
    if not base.exists():
        raise UserError(f"--base {base}: not found (a local Hugging Face model folder is expected, e.g. "
                        ".cache/models/SmolLM2-135M-Instruct from tools/fetch_smollm2.py)")
    if base.is_file() or not (base / "config.json").is_file():
        raise UserError(f"--base {base}: not a Hugging Face model folder (no config.json); training needs the "
                        "folder, not a .gguf file")
    offline_hub()
    try:
        from transformers import AutoConfig
        from transformers.models.auto.modeling_auto import MODEL_FOR_CAUSAL_LM_MAPPING_NAMES
    except ImportError as exc:
        raise UserError(f"training needs the 'llm' extra (torch, transformers, trl, datasets): {exc}") from exc
    try:
        config = AutoConfig.from_pretrained(base)
    except (OSError, ValueError) as exc:
        raise UserError(f"--base {base}: config.json does not load as a model configuration ({exc})") from None
    if config.model_type not in MODEL_FOR_CAUSAL_LM_MAPPING_NAMES:
        raise UserError(f"--base {base}: a {config.model_type!r} model is not a causal language model; "
                        "the policy needs one that generates text (e.g. Llama, Qwen2, SmolLM2)")
    if not any(base.glob("*.safetensors")) and not any(base.glob("*.bin")):
        raise UserError(f"--base {base}: no weights (*.safetensors or *.bin) in the folder")
    return str((config.architectures or [config.model_type])[0])


def load_for_training(base: Path, train_layers: int = 0) -> tuple[Any, Any]:
    """Model (float32: CPU training) and tokenizer of a local folder.

    With `train_layers` > 0 only the top that many decoder layers and the final norm learn: the backward
    pass then stops there (measured on SmolLM2-135M, one 735-token prompt, one core: 7 s against 16 s
    for a step of the full model; bfloat16 autocast was slower still, 48 s, on these CPUs).
    """
    offline_hub()
    import torch
    from transformers import AutoModelForCausalLM, AutoTokenizer

    from planner.policies.transformers_backend import cpu_threads
    torch.set_num_threads(cpu_threads())
    tokenizer = AutoTokenizer.from_pretrained(base)
    if tokenizer.pad_token is None:
        tokenizer.pad_token = tokenizer.eos_token
    model = AutoModelForCausalLM.from_pretrained(base, dtype=torch.float32)
    layers = getattr(getattr(model, "model", None), "layers", None)
    if train_layers and layers is not None and train_layers < len(layers):
        for p in model.parameters():
            p.requires_grad_(False)
        for layer in list(layers)[-train_layers:]:
            for p in layer.parameters():
                p.requires_grad_(True)
        for p in model.model.norm.parameters():
            p.requires_grad_(True)
    return model, tokenizer


def save_model(model: Any, tokenizer: Any, out: Path) -> None:
    """Write a plain HF folder in bfloat16 (what the transformers and vLLM backends load as it is)."""
    import torch
    out = Path(out)
    tmp = out.with_name(f".{out.name}.tmp")
    model.to(torch.bfloat16).save_pretrained(tmp)
    tokenizer.padding_side = "left"
    tokenizer.save_pretrained(tmp)
    if out.exists():
        import shutil
        shutil.rmtree(out)
    tmp.rename(out)
