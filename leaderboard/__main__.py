"""``python -m leaderboard``: the ``leaderboard`` command line (``leaderboard.cli``)."""

import sys

from leaderboard.cli import main

sys.exit(main())
