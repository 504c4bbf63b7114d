"""Kernel index (gimbalsym.numeric.kernel_index): a warm run finds its compiled SIMD
kernels by their inputs and generates no C; a corrupt, foreign or stale entry is a miss
that rebuilds the right kernel (the same numbers, bit for bit), never a wrong one."""

from __future__ import annotations

import json
import shutil

import numpy as np
import pytest

from gimbalsym.numeric import compile as comp
from gimbalsym.numeric import kernel_index, simd
from gimbalsym.simulation import integrators, ship_runs
from gimbalsym.simulation.ship_configs import run_spec
from gimbalsym.simulation.ship_settings import ShipCampaignSettings, hydrodynamics
from tests.conftest import seed_compiled_objects

SETTINGS = ShipCampaignSettings(frequencies_hz=(0.8,), duration=2.0, window=1.0,
                                hydro_source="analytic")
# judged by its energy audit (no step-doubling run on the scalar function): the batch
# kernel and the sampled outputs' and singularity maps are all indexed
SPEC = ("ship_full_gimbal", "pto")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """A compiled-code cache holding this block's kernels and index (built once)."""
    root = tmp_path_factory.mktemp("kernels")
    seed_compiled_objects(root)  # no index: every kernel is printed and looked up
    with pytest.MonkeyPatch.context() as mp:
        block, made = _runner(root, mp)()
    return root, block, made


@pytest.fixture
def run(built, tmp_path, monkeypatch):
    """``run() -> (block, C sources generated)`` as a fresh process would, on a copy of
    the built cache (its own index to damage)."""
    shutil.copytree(built[0] / "compiled", tmp_path / "compiled")
    return _runner(tmp_path, monkeypatch)


def _runner(root, monkeypatch):
    monkeypatch.setenv("GIMBALSYM_CACHE_DIR", str(root))
    made = []
    for name in ("rk4_source", "map_source"):
        real = getattr(simd, name)
        monkeypatch.setattr(simd, name, lambda *a, _r=real, _n=name, **k: (made.append(_n),
                                                                            _r(*a, **k))[1])
    real_cf = comp.compile_functions
    monkeypatch.setattr(comp, "compile_functions",
                        lambda *a, **k: (made.append("casadi"), real_cf(*a, **k))[1])
    hydro = hydrodynamics(SETTINGS)

    def once():
        monkeypatch.setattr(integrators, "_RUN_CACHE", {})
        ship_runs._system.cache_clear()  # new Systems: no compiled maps held
        del made[:]
        block = ship_runs.run_block(run_spec(*SPEC), hydro, SETTINGS, (0.8,))
        return block, list(made)

    return once


def _entries(tmp_path):
    return sorted((tmp_path / "compiled" / "index").glob("*.json"))


def _same(a, b):
    assert list(a.data_vars) == list(b.data_vars)
    for k in a.data_vars:
        assert a[k].values.tobytes() == b[k].values.tobytes(), k


def test_a_warm_run_generates_no_code(built, run, tmp_path):
    _, cold, made = built
    assert "rk4_source" in made and "map_source" in made  # built: C printed
    assert len(_entries(tmp_path)) >= 2  # batch kernel, outputs map
    assert np.isfinite(cold["energy_closure"].values).all()  # the trust check ran
    warm, made = run()
    assert made == []  # no C source printed, no CasADi code generation
    _same(warm, cold)


@pytest.mark.parametrize("damage", ["garbage", "other_key", "foreign_object", "bad_hash",
                                    "missing_object"])
def test_a_damaged_entry_is_a_miss_and_rebuilds_the_right_kernel(run, tmp_path, damage):
    cold, made = run()
    assert made == []
    entries = _entries(tmp_path)
    docs = [json.loads(p.read_text()) for p in entries]
    for i, (p, doc) in enumerate(zip(entries, docs, strict=True)):
        other = docs[(i + 1) % len(docs)]
        if damage == "garbage":
            p.write_bytes(b"\x00{not json")
        elif damage == "other_key":
            p.write_text(json.dumps(doc | {"key": other["key"]}))
        elif damage == "foreign_object":  # a valid object of another kernel, its true hash
            p.write_text(json.dumps(doc | {"object": other["object"],
                                           "sha256": other["sha256"]}))
        elif damage == "bad_hash":
            p.write_text(json.dumps(doc | {"sha256": "0" * 64}))
        else:
            p.write_text(json.dumps(doc | {"object": "gimbalsym_simd_gone.so"}))
    again, made = run()
    assert "rk4_source" in made  # not trusted: printed and looked up by its source again
    _same(again, cold)
    healed, made = run()  # the entries were rewritten
    assert made == []
    _same(healed, cold)


def test_keys_are_exact_values_only():
    assert kernel_index.exact(0.1) == {"float": (0.1).hex()}
    assert kernel_index.exact((1, "a", [2.5, None, True])) == [1, "a", [{"float": (2.5).hex()},
                                                                      None, True]]
    with pytest.raises(TypeError, match="no exact key form"):
        kernel_index.exact(object())
    # an input without an exact form is not indexed (the kernel is still built)
    assert kernel_index.make_key({"family": object()}, simd.FLAGS) is None
    k1 = kernel_index.make_key({"h": 0.1 + 0.2}, simd.FLAGS)
    k2 = kernel_index.make_key({"h": 0.3}, simd.FLAGS)
    assert k1 is not None and kernel_index.digest(k1) != kernel_index.digest(k2)


def test_an_edit_elsewhere_in_gimbalsym_is_a_miss_but_no_recompilation(run, monkeypatch):
    cold, _ = run()
    builds = []
    real = comp._build
    monkeypatch.setattr(comp, "_build", lambda *a, **k: (builds.append(a), real(*a, **k))[1])
    kernel_index.code_digest.cache_clear()
    monkeypatch.setattr(kernel_index, "code_digest", lambda: "0" * 64)  # "edited source"
    again, made = run()
    assert "rk4_source" in made  # another index key: the C is printed once ...
    assert builds == []  # ... and found in the object cache: the same kernel, no compiler
    _same(again, cold)
