"""Hostile demo folders, dataset folders and YAML / JSON documents: one error naming the file,
or data that reads back valid."""

from __future__ import annotations

import json
import shutil
import struct
import zipfile

import numpy as np
import pytest
from fuzzkit import assert_one_error, byte_mutations, fuzz, junk, only_touching
from hypothesis import event, given
from hypothesis import strategies as st
from test_fuzz_csv import SCENE, to_csv

from recordings import FREE, free_recording
from smedirl.dataset import DatasetOptions, build_dataset, cached_hash, input_hash
from smedirl.demos import MAX_FILE_NAME, import_csv, read_demos
from smedirl.errors import InputError
from smedirl.fields import is_identifier, read_json, read_yaml
from smedirl.irl.data import META_FILE, SAMPLES_FILE, read_dataset
from smedirl.sim import save_log

MANIFEST = {
    "format": "smedirl-demos",
    "version": 1,
    "scene": {"name": "doorway", "source": SCENE.source},
    "demos": [
        {"file": "demo_000.npz", "episode": "free", "run": 0, "seed": 0, "policy": "import", "status": "success"}
    ],
}
ENTRY_FIELDS = {
    "file": st.one_of(
        st.sampled_from(["demo_000.npz", "../demo_000.npz", "/etc/passwd", "nothere.npz", "", "x" * 200]), junk
    ),
    "episode": st.one_of(st.just("free"), st.text(max_size=10), junk),
    "run": st.one_of(st.integers(-3, 2**33), junk),
    "seed": st.one_of(st.integers(-3, 2**33), junk),
    "label_from": st.one_of(st.floats(-1, 20), junk),
    "label_until": st.one_of(st.floats(-1, 20), st.none(), junk),
    "status": junk,
}


@pytest.fixture(scope="module")
def demo_folder(tmp_path_factory):
    """A folder holding one imported demonstration log (no manifest yet)."""
    folder = tmp_path_factory.mktemp("demo")
    (folder / "rec.csv").write_bytes(to_csv(["time", "robot_x", "robot_y", "human_x", "human_y"], free_recording()))
    save_log(import_csv(folder / "rec.csv", SCENE, FREE), folder / "demo_000.npz")
    return folder


@st.composite
def manifests(draw) -> dict:
    """The one-demo manifest with entry fields (or the whole document's) replaced."""
    doc = json.loads(json.dumps(MANIFEST))
    entry = doc["demos"][0]
    for key in draw(st.lists(st.sampled_from(sorted(ENTRY_FIELDS)), max_size=3, unique=True)):
        entry[key] = draw(ENTRY_FIELDS[key])
    if draw(st.integers(0, 4)) == 0:
        doc[draw(st.sampled_from(["format", "version", "demos", "extra"]))] = draw(junk)
    return doc


def read_or_error(folder):
    """read_demos(folder): checked demos, or one InputError naming the manifest or a log."""
    try:
        demos = read_demos(folder)
    except InputError as err:
        assert err.source.startswith(str(folder)) and "\n" not in str(err)  # the manifest or a log it names
        event(f"rejected: {err.field}")
        return None
    event("accepted")
    for demo, log in demos:
        assert is_identifier(demo.file, MAX_FILE_NAME) and (folder / demo.file).is_file()
        assert 0 <= demo.run < 2**32 and 0 <= demo.seed < 2**32 and demo.label_from >= 0
        assert demo.label_until is None or demo.label_until >= demo.label_from
        assert np.isfinite(log.robot_position).all() and 0 < log.dt <= 1
    return demos


@fuzz(150)
@given(doc=manifests())
def test_structured_manifest(demo_folder, tmp_path, doc):
    folder = tmp_path / "demos"
    shutil.copytree(demo_folder, folder, dirs_exist_ok=True)
    (folder / "manifest.json").write_text(json.dumps(doc, allow_nan=True))
    with only_touching(tmp_path):
        read_or_error(folder)


@fuzz(80)
@given(data=byte_mutations(json.dumps(MANIFEST, indent=1).encode()))
def test_mutated_manifest_bytes(demo_folder, tmp_path, data):
    folder = tmp_path / "demos"
    shutil.copytree(demo_folder, folder, dirs_exist_ok=True)
    (folder / "manifest.json").write_bytes(data)
    with only_touching(tmp_path):
        read_or_error(folder)


@fuzz(60)
@given(data=st.data())
def test_mutated_log_bytes(demo_folder, tmp_path, data):
    folder = tmp_path / "demos"
    shutil.copytree(demo_folder, folder, dirs_exist_ok=True)
    log = folder / "demo_000.npz"
    log.write_bytes(data.draw(byte_mutations(log.read_bytes())))
    (folder / "manifest.json").write_text(json.dumps(MANIFEST))
    with only_touching(tmp_path):
        read_or_error(folder)


def member_offsets(path) -> dict[str, int]:
    """Byte offsets in the .npz archive at path: its first member's compression method field (in
    the central directory, which the reader trusts) and the middle of that member's compressed data."""
    with zipfile.ZipFile(path) as archive:
        info = archive.infolist()[0]
    raw = path.read_bytes()
    name_length, extra_length = struct.unpack_from("<HH", raw, info.header_offset + 26)
    data_start = info.header_offset + 30 + name_length + extra_length
    return {"method": raw.index(b"PK\x01\x02") + 10, "data": data_start + info.compress_size // 2}


@pytest.mark.parametrize("part", ["data", "method"])
def test_corrupt_log_is_one_error(demo_folder, tmp_path, part):
    folder = tmp_path / "demos"
    shutil.copytree(demo_folder, folder)
    log = folder / "demo_000.npz"
    data = bytearray(log.read_bytes())
    data[member_offsets(log)[part]] ^= 0xFF
    log.write_bytes(bytes(data))
    (folder / "manifest.json").write_text(json.dumps(MANIFEST))
    with pytest.raises(InputError):
        read_demos(folder)


@pytest.fixture(scope="module")
def built(demo_folder, tmp_path_factory):
    """A demo folder with its manifest and a dataset built from it."""
    folder = tmp_path_factory.mktemp("built")
    shutil.copytree(demo_folder, folder / "demos")
    (folder / "demos" / "manifest.json").write_text(json.dumps(MANIFEST))
    assert build_dataset(folder / "demos", folder / "data") is True
    return folder


@fuzz(80)
@given(target=st.sampled_from([META_FILE, SAMPLES_FILE]), data=st.data())
def test_a_damaged_dataset_is_never_up_to_date(built, tmp_path, target, data):
    """A dataset folder with a file mutated or removed reads back as one error, and the cache
    only calls it up to date when it reads back intact from the same inputs."""
    out = tmp_path / "data"
    shutil.copytree(built / "data", out, dirs_exist_ok=True)
    original = (out / SAMPLES_FILE).read_bytes()
    if data.draw(st.integers(0, 5)) == 0:
        (out / target).unlink()
    else:
        (out / target).write_bytes(data.draw(byte_mutations((out / target).read_bytes())))
    with only_touching(tmp_path):
        try:
            read_dataset(out)
        except InputError as err:
            assert_one_error(err, out / META_FILE, out / SAMPLES_FILE)
        digest = input_hash([built / "demos"], DatasetOptions())
        if cached_hash(out) == digest:  # what `smedirl dataset` reports as up to date
            assert (out / SAMPLES_FILE).read_bytes() == original
            event("up to date")
        else:
            event("rebuild")


json_values = st.recursive(
    st.one_of(st.none(), st.booleans(), st.integers(), st.floats(), st.text(max_size=8)),
    lambda inner: st.one_of(st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=4)),
    max_leaves=20,
)
bombs = st.sampled_from(
    [
        b"[" * 50_000,
        b"a: &a [1, 2]\nb: &b [*a, *a, *a, *a]\nc: &c [*b, *b, *b, *b]\nd: [*c, *c, *c, *c]\n",
        b"a: &a [*a]\n",
        b"x: " + b"9" * 10_000 + b"\n",
        b'"\\ud800": 1\n',
        b"? [a, b]\n: 1\n",
        b"x: !!python/object:os.system ls\n",
        b"x: !!binary AAA=====\n",
        b"\xef\xbb\xbfx: 1\n",
    ]
)


@fuzz(100)
@given(data=st.one_of(bombs, st.binary(max_size=64), json_values.map(lambda v: json.dumps(v).encode())))
def test_documents_parse_or_fail_with_one_error(tmp_path, data):
    path = tmp_path / "doc"
    path.write_bytes(data)
    for reader in (read_yaml, read_json):
        with only_touching(tmp_path):
            try:
                reader(path)
            except InputError as err:
                assert_one_error(err, path)
