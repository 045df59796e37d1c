"""Atomic writes: all or nothing, with the permissions a plain write would give."""

from __future__ import annotations

import os
import stat

import pytest

from carebook.atomic import atomic_path, write_text
from carebook.errors import CarebookError


def mode(path) -> int:
    return stat.S_IMODE(os.stat(path).st_mode)


def test_a_new_file_follows_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        write_text(tmp_path / "plan.txt", "1. remind\n")
    finally:
        os.umask(old)
    assert mode(tmp_path / "plan.txt") == 0o640
    assert (tmp_path / "plan.txt").read_text() == "1. remind\n"


def test_rewriting_keeps_the_old_permissions(tmp_path):
    target = tmp_path / "plan.txt"
    target.write_text("old")
    target.chmod(0o604)
    write_text(target, "new")
    assert mode(target) == 0o604 and target.read_text() == "new"


def test_a_failure_leaves_the_old_file_and_no_temporary(tmp_path):
    target = tmp_path / "plan.txt"
    target.write_text("old")

    def draw_half() -> None:
        with atomic_path(target) as temporary:
            temporary.write_text("half")
            raise RuntimeError("the figure could not be drawn")

    with pytest.raises(RuntimeError):
        draw_half()
    assert target.read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plan.txt"]


def test_a_file_where_a_folder_should_be_is_a_clear_error(tmp_path):
    (tmp_path / "out").write_text("not a folder")
    with pytest.raises(CarebookError, match="cannot write"):
        write_text(tmp_path / "out" / "plan.txt", "x")
