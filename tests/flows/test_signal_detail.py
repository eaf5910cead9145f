"""The run's state names a signal that stopped it, even where Prefect's TerminationSignal surfaced
wrapped in another error: raised inside a pydantic serializer it becomes a PydanticSerializationError
("Error calling function `_ser_model`: TerminationSignal"), which a run's state once quoted."""

from __future__ import annotations

import signal

import pytest
from prefect.exceptions import TerminationSignal
from pydantic import BaseModel, model_serializer

from flows.nightly import _one_line


class _Stopped(BaseModel):
    """A model whose serializer is where the signal lands."""

    x: int = 1

    @model_serializer(mode="wrap")
    def _ser_model(self, handler):
        raise TerminationSignal(signal=signal.SIGTERM)


def test_a_wrapped_termination_signal_is_named_as_the_signal() -> None:
    with pytest.raises(BaseException) as caught:
        _Stopped().model_dump()
    assert type(caught.value).__name__ == "PydanticSerializationError"
    assert _one_line(caught.value).startswith("TerminationSignal")
    assert _one_line(ValueError("bad\nsecond line")) == "ValueError: bad"
