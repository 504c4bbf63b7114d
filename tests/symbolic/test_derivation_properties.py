"""Properties of the symbolic derivations: determinism and the per-coordinate option."""

from __future__ import annotations

import hashlib
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sympy as sp

from gimbalsym.catalogue import MODELS
from gimbalsym.paths import import_derivation
from gimbalsym.symbolic import derive

REPO = Path(__file__).resolve().parents[2]


def _fingerprint(eom) -> tuple[str, str]:
    return sp.srepr(eom.mass_matrix), sp.srepr(eom.forcing)


@pytest.fixture(scope="module")
def derived():
    """``derived(name)``: ``name``'s equations derived once in this process for the module
    (its first derivation; freed with the module)."""
    eoms = {}

    def first(name: str):
        if name not in eoms:
            eoms[name] = import_derivation(name).define().eom
        return eoms[name]

    return first


@pytest.mark.parametrize("name", list(MODELS))
def test_deriving_twice_gives_identical_srepr(name, derived):
    a, b = derived(name), import_derivation(name).define().eom
    assert _fingerprint(a) == _fingerprint(b)
    assert sp.srepr(a.generalised_forces) == sp.srepr(b.generalised_forces)
    assert a.parameters == b.parameters


_SCRIPT = """
import hashlib, json, sys
import sympy as sp
from gimbalsym.paths import import_derivation
out = {}
for name in sys.argv[1:]:
    e = import_derivation(name).define().eom
    text = sp.srepr(e.mass_matrix) + "|" + sp.srepr(e.forcing)
    out[name] = hashlib.sha256(text.encode()).hexdigest()
print(json.dumps(out))
"""


def _hashes_in_fresh_interpreter(seed: str) -> dict[str, str]:
    env = dict(os.environ, PYTHONHASHSEED=seed)
    env["PYTHONPATH"] = os.pathsep.join(filter(None, [str(REPO), env.get("PYTHONPATH")]))
    run = subprocess.run([sys.executable, "-c", _SCRIPT, *MODELS], cwd=REPO, env=env,
                         capture_output=True, text=True, timeout=120, check=True)
    return json.loads(run.stdout.strip().splitlines()[-1])


@pytest.mark.slow
def test_derivation_is_independent_of_the_hash_seed(derived):
    """Set iteration order changes with PYTHONHASHSEED; the printed equations must not."""
    first, second = _hashes_in_fresh_interpreter("1"), _hashes_in_fresh_interpreter("12345")
    assert set(first) == set(MODELS)
    assert first == second
    here = {}
    for name in MODELS:  # this process's own hash seed (a third one)
        e = derived(name)
        text = sp.srepr(e.mass_matrix) + "|" + sp.srepr(e.forcing)
        here[name] = hashlib.sha256(text.encode()).hexdigest()
    assert here == first


def _plane_lagrangians():
    mod = import_derivation("gimbal_2dof")
    c = import_derivation("_common")
    theta, phi = c.coordinate("theta_p"), c.coordinate("phi_p")
    X, Y, Z = c.coordinate("X_p"), c.coordinate("Y_p"), c.coordinate("Z_p")
    sym = c.symbol
    T_t, V_t = mod.plane_lagrangian(theta, phi, sym("m_theta_p"), sym("l_theta_p"),
                                    sym("I_theta_p"), X, Z)
    T_f, V_f = mod.plane_lagrangian(phi, theta, sym("m_phi_p"), sym("l_phi_p"),
                                    sym("I_phi_p"), Y, Z)
    return c, (theta, phi), (X, Y, Z), T_t - V_t, T_f - V_f


def test_per_coordinate_lagrangians_differ_from_one_summed_lagrangian():
    c, (theta, phi), inputs, L_t, L_f = _plane_lagrangians()
    t = c.t
    per = derive({theta: L_t, phi: L_f}, [theta, phi], inputs=inputs)
    one = derive(L_t + L_f, [theta, phi], inputs=inputs)
    assert per.single_lagrangian is False and one.single_lagrangian is True
    assert per.coordinates == one.coordinates and per.accelerations == one.accelerations
    diff = (one.residual() - per.residual()).applyfunc(lambda e: sp.simplify(sp.expand(e)))
    assert diff[0] != 0 and diff[1] != 0
    # the difference is exactly the Euler-Lagrange expression of the *other* plane's
    # Lagrangian in each coordinate (what the per-coordinate option leaves out)
    for i, (q, L_other) in enumerate(((theta, L_f), (phi, L_t))):
        el = sp.diff(sp.diff(L_other, q.diff(t)), t) - sp.diff(L_other, q)
        assert sp.simplify(sp.expand(diff[i] - per.plain(el))) == 0
    # the other plane's Lagrangian has no speed of this coordinate: M is the same, f is not
    assert (one.mass_matrix - per.mass_matrix).applyfunc(sp.expand) == sp.zeros(2, 2)
    assert (one.forcing - per.forcing).applyfunc(sp.expand) != sp.zeros(2, 1)


def test_per_coordinate_path_reproduces_the_catalogue_gimbal():
    c, (theta, phi), inputs, L_t, L_f = _plane_lagrangians()
    per = derive({theta: L_t, phi: L_f}, [theta, phi], inputs=inputs)
    eom = import_derivation("gimbal_2dof").define().eom
    gen_off = {p: 0 for p in eom.parameters if p.name.startswith("n_gen_")}
    conservative = (sp.Matrix(eom.mass_matrix).subs(gen_off) * sp.Matrix(eom.accelerations)
                    - sp.Matrix(eom.forcing - eom.generalised_forces).subs(gen_off))
    assert (per.residual() - conservative).applyfunc(sp.expand) == sp.zeros(2, 1)


def test_per_coordinate_mapping_must_cover_exactly_the_coordinates():
    c, (theta, phi), inputs, L_t, _ = _plane_lagrangians()
    with pytest.raises(ValueError, match="per-coordinate"):
        derive({theta: L_t}, [theta, phi], inputs=inputs)
