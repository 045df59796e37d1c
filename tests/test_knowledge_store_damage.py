"""A protocol store damaged from outside: every read names the file and what is wrong."""

from __future__ import annotations

from datetime import UTC, datetime

import pytest

from carebook.cli import main
from carebook.knowledge.customise import customise
from carebook.knowledge.store import ProtocolStore, StoreError


@pytest.fixture(scope="module")
def find_bottle():
    return customise("medication", {"find_bottle": "yes"})


@pytest.fixture
def store(tmp_path, find_bottle):
    store = ProtocolStore(tmp_path / "store", lambda: datetime(2026, 3, 1, 20, 0, tzinfo=UTC))
    store.save(find_bottle, "write")
    return store


def version_file(store, name, number=1):
    return store.root / "medication" / f"v{number:04d}" / name


@pytest.mark.parametrize(("content", "message"), [
    (b"garbage{\n", "not valid JSON"),
    (b"{}", "the field 'time' is missing"),
    (b"[]", "expected a JSON object, got a list"),
    (b'{"time": 3, "role": "write"}', "the field 'time' should be a string, got 3"),
    (b'{"time": "t", "role": "write", "reverts": "x"}',
     "the field 'reverts' should be a whole number or null"),
    (b'{"time": "t", "role": "write", "changes": [1]}', "'changes' should be a list of str"),
    (b"\xff\xfe\x80binary", "not UTF-8 text"),
])
def test_a_damaged_meta_file_is_named_with_what_is_wrong(store, content, message):
    meta = version_file(store, "meta.json")
    meta.write_bytes(content)
    for read in (lambda: store.history("medication"), lambda: store.version("medication", 1),
                 lambda: store.diff("medication", 0, 1)):
        with pytest.raises(StoreError) as caught:
            read()
        assert str(caught.value).startswith(f"{meta}: damaged protocol store: ")
        assert message in str(caught.value)


@pytest.mark.parametrize(("name", "content", "message"), [
    ("answers.yaml", b"- a list\n", "expected a mapping of answers"),
    ("answers.yaml", b"key: [unclosed\n", "not valid YAML"),
    ("plan.json", b'{"nodes": {}}', "not a carebook plan graph"),
    ("plan.json", b"[1, 2]", "not a carebook plan graph"),
    ("domain.pddl", b"\x80\x81", "not UTF-8 text"),
])
def test_other_damaged_files_are_named(store, name, content, message):
    version_file(store, name).write_bytes(content)
    with pytest.raises(StoreError, match=message) as caught:
        store.history("medication")
    assert str(version_file(store, name)) in str(caught.value)


def test_a_leftover_empty_version_folder_is_reported_and_never_overwritten(store, find_bottle):
    leftover = store.root / "medication" / "v0009"
    leftover.mkdir()
    with pytest.raises(StoreError, match=r"meta\.json: damaged protocol store: the file is "
                                         r"missing.*v0009 was changed by something else"):
        store.history("medication")
    with pytest.raises(StoreError, match="v0009"):  # the newest version is the damaged one
        store.save(find_bottle, "write")
    assert list(leftover.iterdir()) == []  # nothing written into it
    assert store.version("medication", 1).number == 1  # intact versions still read
    leftover.rmdir()
    assert [v.number for v in store.history("medication")] == [0, 1]


def test_a_version_in_the_way_is_never_overwritten(store, find_bottle, monkeypatch):
    """Another writer saved the same number meanwhile: refused, nothing half-written."""
    taken = store.root / "medication" / "v0002"
    taken.mkdir()
    (taken / "meta.json").write_text("theirs")
    monkeypatch.setattr(store, "numbers", lambda protocol: [1])
    with pytest.raises(StoreError, match=r"cannot save version 2.*nothing was written"):
        store.save(find_bottle, "write")
    assert sorted(p.name for p in (store.root / "medication").iterdir()) == ["v0001", "v0002"]
    assert (taken / "meta.json").read_text() == "theirs"


def test_cli_reads_of_a_damaged_store_exit_2_naming_the_file(capsys, store):
    meta = version_file(store, "meta.json")
    meta.write_text("garbage{\n")
    for argv in (["history", "medication"], ["diff", "medication", "0", "1"],
                 ["revert", "medication", "0"], ["history", "medication", "--json"]):
        code = main(["protocols", *argv, "--store", str(store.root)])
        out, err = capsys.readouterr()
        assert code == 2 and out == "" and "Traceback" not in err
        assert err.startswith(f"carebook: error: {meta}: damaged protocol store: not valid JSON")
    assert [p.name for p in meta.parent.parent.iterdir()] == ["v0001"]  # revert wrote nothing
