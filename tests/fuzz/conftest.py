"""Hypothesis keeps its caches (the constants it mines from source files) in a tmp folder, not
in a `.hypothesis/` folder of the working tree: set before any test module is collected, and
removed when the session's interpreter exits."""

from __future__ import annotations

import atexit
import shutil
import tempfile

from hypothesis.configuration import set_hypothesis_home_dir

_HOME = tempfile.mkdtemp(prefix="smedirl-hypothesis-")
set_hypothesis_home_dir(_HOME)
atexit.register(shutil.rmtree, _HOME, ignore_errors=True)
