# Documentation site: `pip install ".[docs]" && mkdocs build --strict` (tests/package/test_docs_site.py
# builds it the same way, warnings as errors).  API pages and executed notebooks are generated
# by docs/hooks/site.py.
site_name: gimbalsym
site_description: Symbolic-to-numeric multibody modelling of gimballed pendulum wave-energy harvesters on ships
docs_dir: docs
strict: true  # warnings are errors, also for a plain `mkdocs build`
exclude_docs: |
  hooks/
  *.py
theme:
  name: material
  font: false  # system fonts: the site loads nothing from the network (tests/package/test_docs_site.py)
  features:
    - navigation.sections
# The topic files are collected into ERRATA.md; they stay reachable by its links.
not_in_nav: |
  errata/*.md
extra_css:
  - css/notebooks.css
hooks:
  - docs/hooks/site.py
  - docs/hooks/maths.py  # TeX -> MathML at build time (no MathJax, no CDN)
markdown_extensions:
  - tables
  - toc:
      permalink: true
  - admonition
  - pymdownx.arithmatex:
      generic: true
plugins:
  - search
  # The face page documents its lazy functions where they are defined, so those also have
  # an anchor on their package's page: a cross-reference takes the closer one.
  - autorefs:
      resolve_closest: true
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_if_no_docstring: false
            members_order: source
            merge_init_into_class: true
            # the docstrings' Sphinx roles (:func:`x`, :math:`x`) as cross-references and maths
            extensions:
              - docs/hooks/sphinx_roles.py:SphinxRoles
  - mkdocs-jupyter:
      include: ["*.ipynb"]
      execute: false
      allow_errors: false
      include_source: true
      cache: false
validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn  # a link to a folder or a missing file fails the build
  anchors: warn
nav:
  - Home: index.md
  - Architecture: architecture.md
  - Guides:
      - Command line: cli.md
      - Your own model: own_models.md
      - The full gimbal: full_gimbal.md
      - Waves and sea states: waves.md
      - Ship power: ship_power.md
      - Hydrodynamics (BEM): hydro.md
      - Hydrodynamics under way: under_way.md
      - Simulation: simulation.md
      - Your own model: user_models.md
      - 2-DOF vs full gimbal: comparison.md
      - PTO design: pto_design.md
      - PTO control beyond damping: control.md
      - Ship-coupled pendulums: ship_coupled.md
      - "Harvesters on a ship: composition": composition.md
      - "Adding a harvester to a ship (retrofit)": retrofit.md
      - "Identifying a model from measured motion": identification.md
      - The ship in six DOF: ship_6dof.md
      - Irregular seas: irregular_seas.md
      - Ship design (Chapter 7): ship_design.md
      - Linear analysis on the ship: ship_linear.md
      - Harvest in irregular seas: harvest.md
      - Sweeps on a Dask cluster: scale_out.md
      - "Own models: loads, constraints, gravity": loads_constraints.md
      - Thesis errata: ERRATA.md
  - Notebooks:
      - Chapter 4 ship power: notebooks/chapter4_ship_power.ipynb
      - Chapter 5 gimbal experiments: notebooks/chapter5_gimbal_experiments.ipynb
      - PTO design: notebooks/pto_design.ipynb
      - Optimal PTO control: notebooks/optimal_control.ipynb
      - Chapter 6 ship-coupled: notebooks/chapter6_ship_coupled.ipynb
      - Irregular seas: notebooks/irregular_seas.ipynb
      - Your own model: notebooks/your_own_model.ipynb
      - Ship under way: notebooks/ship_under_way.ipynb
      - Identifying the prototype: notebooks/identification.ipynb
  # API reference: appended by docs/hooks/site.py (one page per package).
