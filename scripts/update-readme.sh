#!/usr/bin/env bash
# Regenerates the config reference in README.md from `aif config` (run after changing defaults).
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${AIF:-build/aif}
python3 - "$cli" <<'PY'
import subprocess, sys
cfg = subprocess.run([sys.argv[1], "config"], check=True, capture_output=True, text=True).stdout
readme = open("README.md").read()
begin, end = "<!-- BEGIN aif config -->\n", "<!-- END aif config -->"
head, rest = readme.split(begin)
_, tail = rest.split(end)
open("README.md", "w").write(head + begin + "```yaml\n" + cfg + "```\n" + end + tail)
PY
