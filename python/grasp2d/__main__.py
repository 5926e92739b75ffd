"""``python -m grasp2d``: the same command line as the ``grasp2d`` console script."""

import sys

from grasp2d.cli import main

sys.exit(main())
