"""examples/random_search.py: the Gymnasium-style loop runs, is deterministic and finds a
policy that walks forward."""

import re
import subprocess
import sys


def test_random_search_runs_and_is_deterministic(source_dir):
    cmd = [sys.executable, str(source_dir / "examples" / "random_search.py"), "--candidates",
           "4", "--steps", "120", "--seed", "3"]
    runs = [subprocess.run(cmd, capture_output=True, text=True, timeout=120) for _ in range(2)]
    for r in runs:
        assert r.returncode == 0, r.stderr
    strip = [re.sub(r" \(\d+ candidates in [0-9.]+ s\)", "", r.stdout) for r in runs]
    assert strip[0] == strip[1]  # same seed, same search, same returns
    best = float(re.search(r"best return ([-+0-9.]+) m", runs[0].stdout).group(1))
    assert best > 0.02  # 120 steps (4.4 s) of the best CPG policy walk forward
    assert runs[0].stdout.count("candidate ") == 4
