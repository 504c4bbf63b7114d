"""Generated artefacts: reproducible, checked in, and refused when missing, stale or corrupt."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import gimbalsym
from gimbalsym.catalogue import MODELS
from gimbalsym.codegen.generate import regenerate
from gimbalsym.errors import (
    CorruptArtefactError,
    MissingArtefactError,
    ModelNotFoundError,
    StaleArtefactError,
)
from gimbalsym.numeric import loader
from gimbalsym.paths import generated_dir


@pytest.fixture(scope="module")
def fresh(tmp_path_factory) -> Path:
    """Every catalogue model regenerated in this process (its own hash seed), once."""
    out = tmp_path_factory.mktemp("fresh")
    regenerate(directory=out)
    return out


def test_checked_in_artefacts_match_a_fresh_regeneration(fresh, repo):
    checked_in = repo / "generated"
    names = sorted(p.name for p in checked_in.iterdir() if p.suffix in (".py", ".md"))
    fresh_names = sorted(p.name for p in fresh.iterdir() if p.suffix in (".py", ".md"))
    assert names == fresh_names
    stale = [n for n in names if (checked_in / n).read_bytes() != (fresh / n).read_bytes()]
    assert not stale, f"generated/ drifted from the derivations: {stale}; run gimbalsym regenerate"


def test_regeneration_is_byte_identical_across_hash_seeds(fresh, tmp_path, repo):
    # a fresh interpreter under a fixed hash seed, other than this process's (random
    # unless PYTHONHASHSEED is set), against this process's regeneration
    seed = "2" if os.environ.get("PYTHONHASHSEED") == "1" else "1"
    out = tmp_path / seed
    env = os.environ | {"PYTHONHASHSEED": seed}
    models = ("gimbal_2dof", "full_gimbal")
    subprocess.run([sys.executable, "-m", "gimbalsym", "regenerate", *models,
                    "--out", str(out)], check=True, env=env, cwd=repo, capture_output=True)
    for name in (f"{m}.py" for m in models):
        assert (out / name).read_bytes() == (fresh / name).read_bytes(), name


@pytest.fixture
def artefacts(tmp_path):
    d = tmp_path / "generated"
    shutil.copytree(generated_dir(), d)
    return d


def test_missing_artefact_names_the_fix(artefacts):
    (artefacts / "full_gimbal.py").unlink()
    with pytest.raises(MissingArtefactError,
                       match=r"full_gimbal.*gimbalsym regenerate full_gimbal"):
        gimbalsym.load_model("full_gimbal", directory=artefacts)


def test_hand_edited_artefact_is_detected(artefacts):
    path = artefacts / "compound_pendulum.py"
    text = path.read_text()
    path.write_text(text.replace("_x0 =", "_x0 = 2*", 1))
    with pytest.raises(CorruptArtefactError, match="integrity"):
        gimbalsym.load_model("compound_pendulum", directory=artefacts)


@pytest.mark.parametrize("damage", ["truncate", "garbage", "no_header"])
def test_corrupt_artefact_is_not_half_loaded(artefacts, damage):
    path = artefacts / "gimbal_2dof.py"
    text = path.read_text()
    if damage == "truncate":
        path.write_text(text[: len(text) // 2])
    elif damage == "garbage":
        path.write_bytes(b"\x00\xff" * 100)
    else:
        path.write_text(text.split("\n", 4)[4])
    with pytest.raises(CorruptArtefactError, match="gimbalsym regenerate gimbal_2dof"):
        gimbalsym.load_model("gimbal_2dof", directory=artefacts)


def test_stale_artefact_after_derivation_change(artefacts, monkeypatch, tmp_path):
    # Edit a copy of the derivations; the artefact's source hash no longer matches.
    from gimbalsym import paths, provenance

    ddir = tmp_path / "derivations"
    shutil.copytree(paths.derivations_dir(), ddir)
    src = ddir / "simple_pendulum.py"
    src.write_text(src.read_text() + "\n# a change\n")
    monkeypatch.setattr(provenance, "derivations_dir", lambda: ddir)
    with pytest.raises(StaleArtefactError, match=r"simple_pendulum.*gimbalsym regenerate"):
        loader.read_artefact("simple_pendulum", artefacts)
    # ... while the untouched models still load.
    loader.read_artefact("compound_pendulum", artefacts)


def test_artefact_is_stale_when_a_derivation_it_imports_changes(artefacts, monkeypatch,
                                                               tmp_path):
    # ship_full_gimbal builds on ship_3dof and full_gimbal: editing either makes it stale.
    from gimbalsym import paths, provenance

    for imported in ("ship_3dof", "full_gimbal"):
        ddir = tmp_path / imported
        shutil.copytree(paths.derivations_dir(), ddir)
        src = ddir / f"{imported}.py"
        src.write_text(src.read_text() + "\n# a change\n")
        monkeypatch.setattr(provenance, "derivations_dir", lambda d=ddir: d)
        with pytest.raises(StaleArtefactError, match=r"ship_full_gimbal.*gimbalsym regenerate"):
            loader.read_artefact("ship_full_gimbal", artefacts)
        loader.read_artefact("simple_pendulum", artefacts)


def test_unknown_model_lists_the_catalogue():
    with pytest.raises(ModelNotFoundError) as info:
        gimbalsym.load_model("double_pendulum")
    for name in MODELS:
        assert name in str(info.value)


def test_every_catalogue_model_has_equations_file(repo):
    for name in MODELS:
        md = (repo / "generated" / f"{name}.md").read_text()
        assert md.startswith(f"# `{name}`")
        assert "$$" in md
