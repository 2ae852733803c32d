"""The `fxcompat` program: the console script (`command`) and `python -m fxcompat`.

Kept apart from `fxcompat.cli` so that `fxcompat --version` answers before the command line's
modules are imported: a script that asks for the version pays for Python's start alone.
"""

import sys


def command() -> int:
    """`fxcompat.cli.main` in a process of its own."""
    if sys.argv[1:2] == ["--version"]:
        # What argparse's version action would print (it acts on the first argument alone).
        from fxcompat import __version__

        print(f"fxcompat {__version__}")
        return 0
    # lark imports interegular whenever it is installed (the tests install it), only to check
    # a grammar's terminals for collisions when a grammar is built strictly; the command never
    # does, and the import costs a tenth of a translation.
    sys.modules.setdefault("interegular", None)  # type: ignore[arg-type]
    from fxcompat.cli import main

    return main()


if __name__ == "__main__":
    sys.exit(command())
