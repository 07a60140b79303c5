"""Every code block in README.md and docs/*.md compiles, runs or is checked against the source.

What is checked, by the block's fence language:
- ```python: run, the blocks of one page in order in one namespace (as a reader would paste them
  into one interpreter), each in a temporary working folder, against the module of the build
  (PYTHONPATH=build/python, as the other tests here). A block that imports an optional package
  that is not installed (gymnasium) is skipped, and so is a later block of its page that fails
  for a name the skipped block would have defined.
- ```cpp: compiled with the build's C++ compiler, `-std=c++20 -fsyntax-only`, against include/,
  src/ and Bullet's headers: every public header (include/aif/*.hpp) is included, then the block
  inside `namespace aif { ... }`.
- ```yaml: a configuration (every top-level key is a config section) is loaded with
  `aif config --config FILE`; anything else is a scene, checked with `aif scene check FILE`.
- ```sh, and untagged blocks whose lines start with `aif ` (a synopsis) or `$ ` (a command and
  its output): each `aif` command's subcommand and every `--option` it names must be listed by
  `aif <subcommand> --help`. Commands are not run.
- other languages (mermaid, text, ...) are not checked.

A block may be preceded (on the line just before its fence, blank lines allowed between) by an
HTML comment that changes this, invisible on the rendered page:
- `<!-- snippet: excerpt of PATH -->`: the block is an excerpt of the repository's file PATH
  (which the build compiles): its lines must appear in PATH in the same order, each compared
  without its leading and trailing blanks; blank lines and lines `// ...` or `# ...` (an
  elision) are left out of the comparison. Use it for code shown out of its context (a function
  body, a table row of config.def, a line of a list): the page then shows the code as it is.
- `<!-- snippet: skip REASON -->`: not checked (a fragment that cannot stand alone and is not an
  excerpt). Say why.

Blocks known to fail in pages not yet fixed are listed in KNOWN_FAILURES below (strict xfail:
the list only shrinks). A test per block, named after the page and the line of its opening
fence, so a failure says where to look. The whole file takes a few seconds (one compiler run per C++ block).
"""

import os
import pathlib
import re
import shlex
import shutil
import subprocess

import pytest

import aif

ROOT = pathlib.Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))

FENCE = re.compile(r"^(\s*)(```+)\s*([A-Za-z0-9_+-]*)\s*$")
MARKER = re.compile(r"^\s*<!--\s*snippet:\s*(.*?)\s*-->\s*$")


class Block:
    def __init__(self, page, line, lang, text, marker):
        self.page = page          # pathlib.Path
        self.line = line          # 1-based line of the opening fence
        self.lang = lang          # "" when untagged
        self.text = text
        self.marker = marker      # the marker comment's text, or ""

    @property
    def id(self):
        return f"{self.page.relative_to(ROOT)}:{self.line}:{self.lang or 'untagged'}"


def read_blocks(page):
    """The fenced blocks of a page, with the snippet marker that precedes each (if any)."""
    lines = page.read_text(encoding="utf-8").splitlines()
    blocks = []
    marker = ""
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            mm = MARKER.match(lines[i])
            if mm:
                marker = mm.group(1)
            elif lines[i].strip():
                marker = ""
            i += 1
            continue
        indent, fence, lang = m.group(1), m.group(2), m.group(3).lower()
        body = []
        j = i + 1
        while j < len(lines) and not (lines[j].strip() == fence and lines[j].startswith(indent)):
            line = lines[j]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            j += 1
        if j == len(lines):
            raise AssertionError(f"{page.relative_to(ROOT)}:{i + 1}: code block never closed")
        blocks.append(Block(page, i + 1, lang, "\n".join(body) + "\n", marker))
        marker = ""
        i = j + 1
    return blocks


ALL_BLOCKS = [b for page in PAGES for b in read_blocks(page)]


# Blocks known to fail, each until its page is fixed: keyed by the page and the block's first
# line (not its line number, which moves as the page is edited). `xfail` is strict: once such a
# block passes, the test fails until its entry is removed, so this list only shrinks. `skip`
# is for a block too slow to run at all. Add nothing here for a page you can fix: mark the block.
KNOWN_FAILURES = {
    ("docs/scenes.md", "object_prior:"):
        ("xfail", "a part of a scene, not a whole one: wants a skip marker or a whole scene"),
    ("docs/python.md", "b = aif.EpisodeBatch(aif.Config(), aif.Scene.default(), seeds=range(64), threads=2)"):
        ("skip", "runs 1000 x 64 x 64 agent steps (minutes): wants a shorter loop or a skip marker"),
}


def _first_line(b):
    return next((l.strip() for l in b.text.splitlines() if l.strip()), "")


def _param(b):
    known = KNOWN_FAILURES.get((str(b.page.relative_to(ROOT)), _first_line(b)))
    marks = []
    if known:
        kind, reason = known
        marks = [pytest.mark.xfail(reason=reason, strict=True) if kind == "xfail"
                 else pytest.mark.skip(reason=reason)]
    return pytest.param(b, id=b.id, marks=marks)


def blocks_of(kind):
    return [_param(b) for b in ALL_BLOCKS if kind(b)]


def test_known_failures_still_exist():
    # An entry whose block is gone (its page fixed by rewriting it) is stale.
    present = {(str(b.page.relative_to(ROOT)), _first_line(b)) for b in ALL_BLOCKS}
    assert set(KNOWN_FAILURES) <= present, set(KNOWN_FAILURES) - present


def is_skipped(b):
    return b.marker.startswith("skip")


def excerpt_path(b):
    m = re.match(r"excerpt of\s+(\S+)$", b.marker)
    return m.group(1) if m else None


def unknown_marker(b):
    return b.marker and not is_skipped(b) and excerpt_path(b) is None


# ------------------------------------------------------------------------------------------
# Markers and excerpts

def test_the_pages_have_code_blocks():
    # The parser found the blocks at all (a broken fence rule would check nothing).
    assert len(ALL_BLOCKS) > 30
    assert {"python", "cpp", "yaml", "sh"} <= {b.lang for b in ALL_BLOCKS}


@pytest.mark.parametrize("block", blocks_of(unknown_marker))
def test_marker_is_known(block):
    pytest.fail(f"{block.id}: unknown snippet marker {block.marker!r} "
                "(known: 'excerpt of PATH', 'skip REASON')")


@pytest.mark.parametrize("block", blocks_of(lambda b: b.marker.startswith("skip")))
def test_a_skip_says_why(block):
    assert block.marker[len("skip"):].strip(), f"{block.id}: a skipped block must say why"


def _compared_lines(text):
    out = []
    for line in text.splitlines():
        s = line.strip()
        if not s or s.startswith("// ...") or s.startswith("# ..."):
            continue
        out.append(s)
    return out


@pytest.mark.parametrize("block", blocks_of(lambda b: excerpt_path(b) is not None))
def test_excerpt_matches_its_source(block):
    path = ROOT / excerpt_path(block)
    assert path.is_file(), f"{block.id}: the excerpt's source {excerpt_path(block)} does not exist"
    source = _compared_lines(path.read_text(encoding="utf-8"))
    at = 0
    for line in _compared_lines(block.text):
        try:
            at = source.index(line, at) + 1
        except ValueError:
            pytest.fail(f"{block.id}: not in {excerpt_path(block)} (after the lines matched "
                        f"before it): {line!r}")


# ------------------------------------------------------------------------------------------
# Python

# One namespace per page, kept across the page's blocks (the tests run in file order).
_namespaces = {}
# Pages with a block skipped for a missing optional package (gymnasium): a later block's
# NameError there is taken as depending on it.
_pages_with_skips = set()


@pytest.mark.parametrize("block", blocks_of(lambda b: b.lang == "python" and not b.marker))
def test_python_block_runs(block, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace = _namespaces.setdefault(block.page, {"__name__": "__doc_snippet__"})
    code = compile(block.text, block.id, "exec")
    try:
        exec(code, namespace)
    except ModuleNotFoundError as e:
        if e.name and e.name.split(".")[0] != "aif":
            _pages_with_skips.add(block.page)
            pytest.skip(f"{block.id}: needs {e.name}, not installed")
        pytest.fail(f"{block.id}: {type(e).__name__}: {e}")
    except NameError as e:
        if block.page in _pages_with_skips:
            pytest.skip(f"{block.id}: depends on a block skipped above ({e})")
        pytest.fail(f"{block.id}: {type(e).__name__}: {e}")
    except Exception as e:  # noqa: BLE001 - the block's own error, with where it is
        pytest.fail(f"{block.id}: {type(e).__name__}: {e}")


# ------------------------------------------------------------------------------------------
# C++

def _cache_value(name):
    # The build tree the module comes from (build/python/aif/__init__.py -> build/).
    cache = pathlib.Path(aif.__file__).resolve().parents[2] / "CMakeCache.txt"
    if cache.is_file():
        for line in cache.read_text(errors="replace").splitlines():
            if line.startswith(name + ":"):
                return line.split("=", 1)[1]
    return ""


def _compiler():
    cxx = os.environ.get("CXX") or _cache_value("CMAKE_CXX_COMPILER") or shutil.which("c++")
    if not cxx or not shutil.which(cxx):
        pytest.skip("no C++ compiler (set CXX)")
    return cxx


def _bullet_includes():
    dirs = _cache_value("BULLET_INCLUDE_DIR") or "/usr/include/bullet"
    return [f"-I{d}" for d in dirs.split(";") if d]


def _public_headers():
    return sorted(p.relative_to(ROOT / "include").as_posix()
                  for p in (ROOT / "include" / "aif").glob("*.hpp"))


@pytest.mark.parametrize("block", blocks_of(lambda b: b.lang == "cpp" and not b.marker))
def test_cpp_block_compiles(block, tmp_path):
    source = tmp_path / "snippet.cpp"
    includes = "".join(f'#include "{h}"\n' for h in _public_headers())
    source.write_text(f"{includes}\nnamespace aif {{\n#line {block.line + 1} \"{block.id}\"\n"
                      f"{block.text}}}  // namespace aif\n")
    command = [_compiler(), "-std=c++20", "-fsyntax-only", f"-I{ROOT / 'include'}",
               f"-I{ROOT / 'src'}", *_bullet_includes(), str(source)]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, f"{block.id} does not compile:\n{done.stderr[-4000:]}"


# ------------------------------------------------------------------------------------------
# YAML: configurations and scenes

def _config_sections():
    return set(aif.Config().to_dict())


@pytest.mark.parametrize("block", blocks_of(lambda b: b.lang == "yaml" and not b.marker))
def test_yaml_block_loads(block, aif_cli, tmp_path):
    yaml = pytest.importorskip("yaml")
    data = yaml.safe_load(block.text)
    assert isinstance(data, dict), f"{block.id}: not a YAML mapping"
    path = tmp_path / "block.yaml"
    path.write_text(block.text)
    if set(data) <= _config_sections():
        command = [aif_cli, "config", "--config", str(path)]
    else:
        command = [aif_cli, "scene", "check", str(path)]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, f"{block.id}: {' '.join(command[1:3])}: {done.stderr.strip()}"


# ------------------------------------------------------------------------------------------
# Shell: aif commands against their --help

def _commands(block):
    """The aif commands of a block: (tokens from `aif` on, whether the block is a synopsis)."""
    lines = block.text.splitlines()
    synopsis = block.lang in ("", "text") and bool(lines) and lines[0].startswith("aif ")
    if synopsis:
        # A synopsis or a list of commands: a line starting with `aif ` starts one, indented
        # lines continue it; `#` starts a comment.
        joined = []
        for line in lines:
            line = line.split("#", 1)[0].rstrip()
            if line.startswith("aif "):
                joined.append(line)
            elif line.startswith(" ") and joined:
                joined[-1] += " " + line.strip()
        texts = joined
    else:
        if block.lang in ("", "text"):
            lines = [l[2:] for l in lines if l.startswith("$ ")]
        texts = re.sub(r"\\\n", " ", "\n".join(lines)).splitlines()   # continued lines
    commands = []
    for line in texts:
        if line.lstrip().startswith("#"):
            continue
        line = re.sub(r"\s#.*$", "", line)
        try:
            tokens = shlex.split(line)
        except ValueError:
            tokens = line.split()
        # Commands separated by | && || ; and GNU parallel's :::
        segment = []
        for t in tokens + [";"]:
            if t in ("|", "&&", ";", "||", ":::", "&") and not synopsis:
                cmd = _from_aif(segment)
                if cmd:
                    commands.append((cmd, synopsis))
                segment = []
            else:
                segment.append(t)
        if synopsis:
            cmd = _from_aif(segment[:-1])
            if cmd:
                commands.append((cmd, synopsis))
    return commands


def _from_aif(tokens):
    """The tokens from the aif program on: `aif` as the command itself, or a path to it (also
    after a wrapper such as `parallel -j 2` or `time`); `aif eval: ...` is a message."""
    for k, t in enumerate(tokens):
        if (t == "aif" and k == 0) or t.endswith("/aif"):
            rest = tokens[k + 1:]
            if rest and rest[0].endswith(":"):
                return []
            return tokens[k:]
    return []


_help = {}


def _help_of(cli, words):
    key = tuple(words)
    if key not in _help:
        done = subprocess.run([cli, *words, "--help"], capture_output=True, text=True)
        _help[key] = done.stdout if done.returncode == 0 else None
    return _help[key]


def _check_command(cli, tokens, synopsis, where):
    words = []
    for t in tokens[1:]:
        if t.startswith("-") or not re.fullmatch(r"[a-z][a-z-]*", t):
            break
        if _help_of(cli, words + [t]) is None:
            break
        words.append(t)
    assert words, f"{where}: `{' '.join(tokens[:2])}`: not an aif subcommand"
    listed = set(re.findall(r"(?<![\w-])(--?[A-Za-z][\w-]*)", _help_of(cli, words)))
    for t in tokens[1 + len(words):]:
        if not synopsis and t.startswith(">"):
            break
        for option in re.findall(r"(?:^|[\[|])(--?[A-Za-z][\w-]*)", t):
            assert option in listed, (f"{where}: `aif {' '.join(words)}` has no option {option} "
                                      f"(per aif {' '.join(words)} --help)")


@pytest.mark.parametrize("block", blocks_of(
    lambda b: not b.marker and (b.lang in ("sh", "bash", "shell") or
                                (b.lang in ("", "text") and _commands(b)))))
def test_shell_block_names_real_options(block, aif_cli):
    for tokens, synopsis in _commands(block):
        _check_command(aif_cli, tokens, synopsis, block.id)
