# The documentation site: `mkdocs build --strict` (run by tests/docs/test_site.py) or `mkdocs serve`.
# Needs `pip install ".[docs]"`.  The API reference is generated from the docstrings at build time
# (docs/_hooks/api_pages.py: one page per layer of tests/test_architecture.py's LAYERS).
site_name: freqlib
site_description: Linear, frequency-domain analysis of the librations of a body with a viscoelastic mantle and a fluid core
repo_url: ""
docs_dir: docs
strict: true
theme:
  name: material
  features:
    - navigation.sections
    - content.code.copy
exclude_docs: |
  _hooks/
  schemas/
  *.py
validation:
  nav:
    omitted_files: warn
    not_found: warn
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
hooks:
  - docs/_hooks/api_pages.py
markdown_extensions:
  - tables
  - admonition
  - toc:
      permalink: true
  - pymdownx.superfences:
      custom_fences:
        - name: mermaid
          class: mermaid
          format: !!python/name:pymdownx.superfences.fence_code_format
plugins:
  - search
  - autorefs
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            members_order: source
            filters: ["!^_"]
            show_signature_annotations: true
            separate_signature: true
            merge_init_into_class: true
nav:
  - Home: index.md
  - Architecture: architecture.md
  - Conventions: conventions.md
  - Body tables: body-schema.md
  - Command line: cli.md
  - Reliability: reliability.md
  - The model:
      - Linear model: linear-model.md
      - Free modes: modes.md
      - Frequency response: response.md
      - Cassini states: cassini.md
      - Time domain: timedomain.md
      - Calibration: calibration.md
      - Observations: observations.md
      - Parametric resonance: parametric.md
      - Periodic response: periodic.md
      - "Real orbit: DE421": ephemeris.md
  - Parameter studies: studies.md
  - Validation:
      - Validation report: validation.md
      - Seed errata: seed-errata.md
      - Gallery: gallery.md
  - Design: design.md
  - "The public API": api.md
  - API reference: []
