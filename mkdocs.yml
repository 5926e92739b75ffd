# The manual: `make docs` builds it offline into site/ (open site/index.html).
#
# MkDocs with the Material theme and mkdocstrings (the pydantic and FastAPI docs' stack) rather
# than Sphinx: every page of grasp2d is already Markdown (docs/*.md and the README render as they
# are, where Sphinx needs MyST and reST directives), and mkdocstrings' Python handler (griffe)
# reads the package's source and the _core.pyi stubs statically, so the API reference needs no
# import of the compiled module and shows exactly the stubbed signatures.
site_name: grasp2d
site_description: Force-closure grasps of planar polygons, after Cornellà & Suárez
docs_dir: docs
site_dir: site
# Plain files that work from the disk (file://) too: links end in index.html.
use_directory_urls: false
strict: true
exclude_docs: |
  hooks.py
  griffe_docstrings.py

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn

theme:
  name: material
  # No fonts from the network: the site is read offline.
  font: false
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
  palette:
    primary: indigo

hooks:
  - docs/hooks.py

plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [python]
          options:
            extensions:
              - docs/griffe_docstrings.py
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: false
            show_symbol_type_heading: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            merge_init_into_class: true
            filters: ["!^_"]

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
  - pymdownx.details

nav:
  - Getting started: index.md
  - Tutorial: tutorial.md
  - Worked examples:
      - Paper 000, the fourth finger: examples/paper000.md
      - Paper 001, independent regions: examples/paper001.md
  - User guide: guide.md
  - How-to:
      - The playground: playground.md
      - Gallery of figures: gallery.md
  - Reference:
      - Command line: reference/cli.md
      - Documents (JSON Schema): reference/schemas.md
      - Python API: reference/python.md
      - Rust crates: reference/rust.md
  - Explanation:
      - Paper 000 in grasp2d: paper000.md
      - Paper 001 in grasp2d: paper001.md
      - Synthesis: synthesis.md
      - Metrics: metrics.md
      - Conventions: conventions.md
      - Robustness: robustness.md
      - Architecture: architecture.md
  - Project:
      - Changelog: changelog.md
      - Contributing: contributing.md
