"""Compare the per-route ``state_hash`` of two results JSON files.

Exits 0 when every route of the first file has the same hash in the second::

    python tools/same_hashes.py before.json after.json
"""

from __future__ import annotations

import json
import sys


def hashes(path: str) -> dict[str, str]:
    """``route_id/repetition -> state_hash`` of one results file."""
    with open(path) as f:
        records = json.load(f)["_checkpoint"]["records"]
    return {
        f"{r['route_id']}/{r.get('repetition', 0)}": r["state_hash"] for r in records
    }


def main() -> int:
    """Command-line entry point."""
    before, after = hashes(sys.argv[1]), hashes(sys.argv[2])
    bad = 0
    for key, h in before.items():
        same = after.get(key) == h
        bad += not same
        verdict = "same" if same else f"DIFFERENT {str(after.get(key))[:16]}"
        print(f"{key}: {h[:16]} {verdict}")
    print(f"{len(before) - bad}/{len(before)} routes with the same state_hash")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
