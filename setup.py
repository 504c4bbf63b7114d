"""Package discovery only; everything else is in pyproject.toml.

pyproject's ``packages.find`` cannot be combined with the ``package-dir`` mapping that installs
the top-level ``derivations/`` and ``generated/`` as ``gimbalsym.derivations`` and
``gimbalsym.generated``, so the list is built here: every package under ``gimbalsym/`` (new
sub-packages are picked up without editing anything) plus those two.
"""

from setuptools import find_packages, setup

setup(
    packages=[
        *find_packages(include=["gimbalsym", "gimbalsym.*"]),
        "gimbalsym.derivations",
        "gimbalsym.generated",
    ]
)
