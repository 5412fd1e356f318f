"""``python -m cae_explore ...``: the cae-explore command."""
import sys

from .cli import main

sys.exit(main())
