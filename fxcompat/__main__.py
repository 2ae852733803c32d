"""`python -m fxcompat` runs the command line."""

import sys

from fxcompat.cli import command

sys.exit(command())
