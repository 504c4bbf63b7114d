"""The garbage collector while a command runs: fewer collections, the caller's settings
restored afterwards (an in-process caller such as these tests keeps its own)."""

from __future__ import annotations

import contextlib
import gc
import io

import pytest

from gimbalsym.cli import main
from gimbalsym.cli._collector import YOUNG_THRESHOLD, command_collector, freeze_imported


def test_a_command_leaves_the_collector_as_it_found_it():
    before = gc.get_threshold()
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["models"]) == 0
    assert gc.get_threshold() == before
    assert gc.get_freeze_count() == 0  # nothing left frozen: garbage is collectable again


def test_inside_a_command_young_collections_are_rarer_and_imports_frozen():
    before = gc.get_threshold()
    with command_collector():
        assert gc.get_threshold() == (YOUNG_THRESHOLD, *before[1:])
        freeze_imported()
        assert gc.get_freeze_count() > 0  # the objects alive now left the generations
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


def test_the_settings_are_restored_when_the_command_fails():
    before = gc.get_threshold()
    with pytest.raises(RuntimeError), command_collector():
        freeze_imported()
        raise RuntimeError("a failing command")
    assert gc.get_threshold() == before and gc.get_freeze_count() == 0


def test_garbage_made_while_frozen_is_still_collected():
    """Cycles made during a command are collected (only what lived before is frozen)."""
    class Node:
        pass

    with command_collector():
        freeze_imported()
        a, b = Node(), Node()
        a.other, b.other = b, a
        del a, b
        assert gc.collect() >= 2  # the two nodes of the cycle, unreachable now
