"""``python -m grasp2d``: the same command line as the ``grasp2d`` console script."""

import sys

from grasp2d.cli import main

# Guarded: Dask's local worker processes (spawned) import the main module again.
if __name__ == "__main__":
    sys.exit(main())
