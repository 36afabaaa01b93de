"""`python -m smedirl.cli ARGS`: the `smedirl` command (e.g. under `python -X importtime`)."""

import sys

from smedirl.cli import main

sys.exit(main())
