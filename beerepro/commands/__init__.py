"""Extra CLI commands: each module here defines a click command named ``command``
(wrapped with ``beerepro.cli.user_errors``); cli.py adds them all to ``beerepro``.
Like cli.py, a command only parses, calls the API and prints."""
