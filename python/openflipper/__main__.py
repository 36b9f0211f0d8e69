"""``python -m openflipper`` is the ``openflipper`` command."""
import sys

from .cli import main

sys.exit(main())
