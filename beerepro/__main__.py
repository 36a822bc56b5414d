"""`python -m beerepro`: the same command line as the `beerepro` script."""
from beerepro.cli import main

if __name__ == "__main__":  # pragma: no cover
    main()
