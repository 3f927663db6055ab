"""Command-line interface: one thin module per command.

Each module ``hybridloc/cli/<name>.py`` defines ``register(subparsers)`` that adds its command and
sets ``func`` to a function taking the parsed arguments and returning an exit code. ``main``
discovers the modules, so adding a command never touches another file. Heavy imports (torch,
matplotlib) happen inside the command functions, so ``hybridloc --help`` stays fast.
"""
