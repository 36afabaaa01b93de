"""Errors cross process boundaries intact: a worker's InputError reaches the parent as itself."""

from __future__ import annotations

import multiprocessing
import pickle

import pytest

from smedirl.errors import InputError, SmedirlError


@pytest.mark.parametrize(
    "err",
    [
        InputError("scene.yaml", "bounds", "expected xmin < xmax"),
        InputError(None, None, "no file"),
        InputError("a\nb.yaml", "k\r", "two\nlines"),
        SmedirlError("plain"),
    ],
)
def test_errors_pickle_round_trip(err):
    back = pickle.loads(pickle.dumps(err))
    assert type(back) is type(err) and str(back) == str(err) and "\n" not in str(err)
    if isinstance(err, InputError):
        assert (back.source, back.field, back.reason) == (err.source, err.field, err.reason)


def _fail(_: int) -> None:
    raise InputError("suite.yaml", "episodes[0].id", "bad id")


def test_input_error_from_a_pool_worker_arrives_intact():
    """Unpickling used to fail in the pool's result thread, which then waited forever."""
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        result = pool.map_async(_fail, [0, 1])
        with pytest.raises(InputError) as err:
            result.get(timeout=60)
    assert err.value.field == "episodes[0].id" and err.value.source == "suite.yaml"
