"""``python -m policy``: the policy command line."""

import sys

from policy.cli import main

sys.exit(main())
