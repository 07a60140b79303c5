#!/usr/bin/env bash
# Regenerates the config reference in docs/config.md (between <!-- BEGIN aif config --> and
# <!-- END aif config -->) from `aif config`; run after changing defaults. tests/docs_test.cpp
# fails until the two agree.
set -euo pipefail
cd "$(dirname "$0")/.."
cli=${AIF:-build/aif}
python3 - "$cli" docs/config.md <<'PY'
import subprocess, sys
cli, page = sys.argv[1], sys.argv[2]
cfg = subprocess.run([cli, "config"], check=True, capture_output=True, text=True).stdout
text = open(page).read()
begin, end = "<!-- BEGIN aif config -->\n", "<!-- END aif config -->"
if text.count(begin) != 1 or text.count(end) != 1:
    sys.exit(f"{page}: expected one {begin.strip()} ... {end} block")
head, rest = text.split(begin)
_, tail = rest.split(end)
open(page, "w").write(head + begin + "```yaml\n" + cfg + "```\n" + end + tail)
print(f"{page}: config reference regenerated from {cli} config")
PY
